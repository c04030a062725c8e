# Does the memoization cache need to be fully associative, and does its replacement policy matter?
#
# Varies the associativity (cache.ways: 1 = direct-mapped, 2 to 16 ways, 0 = fully associative)
# and the replacement policy per set (cache.policy: lru, fifo, random, plru = tree pseudo-LRU) at
# the headline's two capacities, 64 and 1,024 quads, with DS and AAS, on the three benchmark
# scenes at 320x180 and 4 spp, functional (hits and misses do not depend on the timing):
# 6 x 4 x 2 x 2 x 3 = 288 points of about a second. Direct-mapped, every policy is the same (one
# entry per set). At 64 quads on courtyard a direct-mapped cache shades 26% more quads than a
# fully associative LRU one (DS: 65,587 against 52,200), 4 ways 4% more and 8 ways 1.5%; FIFO and
# pseudo-LRU stay within 1% of LRU and random replacement loses about 10%. At 1,024 quads, or on
# arena and subd, the organisation matters much less (subd: 0.3% at most). No figure kind plots
# ways and policy; the second command prints the hit rates from the results table.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/cache_organisation.yaml --jobs 2 --out out/sweeps/cache_organisation
#   .venv/bin/python -c "from blursim import results; t = results.load('out/sweeps/cache_organisation'); print(t.pivot_table('cache.hit_rate', ['scene', 'config.shading.mode', 'config.cache.capacity_quads', 'config.cache.policy'], 'config.cache.ways').round(4).to_string())"
name: cache_organisation
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  frame.spp: 4
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  shading.mode: [ds, aas]
  cache.capacity_quads: [64, 1024]
  cache.ways: [1, 2, 4, 8, 16, 0]
  cache.policy: [lru, fifo, random, plru]
# Points that differ only in their caches and shading share one rasterization (run --variants);
# their sim.wall_seconds is then the group's, which this sweep does not plot.
share_rasterization: true
