# Cache miss curves: how much memoization cache do DS, AAS, CPS and texture space need?
#
# The cache capacity from 16 to 16,384 quads in powers of two, with decoupled sampling (ds),
# the blur-aware AAS grid (aas), coarse pixel shading's screen-aligned rates chosen from the
# same bounds (cps, MODEL.md §5.7) and texture-space texel cells sized by them (texture_space,
# §5.8), on the six benchmark scenes: 11 x 4 x 6 = 264 points. Small by
# default (320x180, 4 spp: each point takes about a second) so the curves come quickly; the
# paper study (configs/studies/paper.yaml) runs this same file at the scenes' full size as its
# `miss_curves` part. The plot
#   .venv/bin/python -m blursim sweep configs/sweeps/miss_curves.yaml     # out/sweeps/miss_curves/
#   .venv/bin/python -m blursim plot miss-curves out/sweeps/miss_curves   # .../figures/
# shows the miss rate (cache.misses / shading.lookups) and the shaded quads per pixel against the
# capacity, DS, AAS, CPS and TSS per scene, with 64 and 1,024 quads marked: where DS's curve is
# still falling at 64 quads, AAS's should be flat already, because its coarser cells make fewer,
# larger quads that a small cache holds.
name: miss_curves
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  frame.spp: 4
  cache.policy: lru
  cache.ways: 0
  output.heatmap: true
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
  - ../../traces/scenes/citadel.yaml
  - ../../traces/scenes/subd11.yaml
  - ../../traces/scenes/arena_blur.yaml
axes:
  shading.mode: [ds, aas, cps, texture_space]
  cache.capacity_quads: [16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384]
# Points that differ only in their caches and shading share one rasterization (run --variants);
# their sim.wall_seconds is then the group's, which this sweep does not plot.
share_rasterization: true
