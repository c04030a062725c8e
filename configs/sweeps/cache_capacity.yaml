# How much memoization cache does decoupled sampling need?
#
# Sweeps the cache capacity from 16 to 16,384 quads in powers of two with DS shading on the
# courtyard scene (camera motion and defocus), at 320x180 and 4 spp so the whole sweep takes
# seconds. The results table shows shading.quads_shaded and shading.rate falling (and
# cache.hit_rate rising) as the cache grows, steeply up to about 64 quads and then slowly, until
# the cache holds the frame's working set (about 1,024 quads at this size) and the curve goes
# flat: capacity beyond the knee buys nothing. shading.mode is an axis of one value so that other
# shading grids can join the comparison by adding a value.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/cache_capacity.yaml  # out/sweeps/cache_capacity/
name: cache_capacity
base: ../ds_1k.yaml
set:
  frame.width: 320
  frame.height: 180
  frame.spp: 4
scenes:
  - ../../traces/scenes/courtyard.yaml
axes:
  cache.capacity_quads: [16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384]
  shading.mode: [ds]
# Points that differ only in their caches and shading share one rasterization (run --variants);
# their sim.wall_seconds is then the group's, which this sweep does not plot.
share_rasterization: true
