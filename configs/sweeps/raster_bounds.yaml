# How many sample tests do the rasterizer's bounds save, and what do smaller tiles cost?
#
# Varies the side of the screen tiles the rasterizer walks (raster.tile_size: 2, 4, 8, 16 px) and
# whether each tile is also held against the triangle's edge planes per time bin
# (raster.edge_bounds: the hull of its lens-corner positions over the bin, MODEL.md §3) on top of
# the per-tile time and lens boxes. Smaller tiles and the planes skip more samples that cannot be
# covered, so raster.sample_tests falls and raster.ste rises, and with them the rasterizer's
# cycles; the tile size also changes the order in which samples reach the memoization cache, so
# shading.quads_shaded and cache.hit_rate move with it, while the planes change nothing but the
# tests. DS with a 1,024-quad cache, timing.mode: cycle, on the three benchmark scenes at 640x360
# and 16 spp: 4 x 2 x 3 = 24 points of about a second. The rasterizer is the bottleneck
# (cycles.bottleneck 2) on every point: on courtyard 2.03M cycles at the default 8-px tiles, 1.89M
# with the planes (STE 0.088 -> 0.096), 1.81M and 1.65M at 4 px (STE 0.122, 0.142), 2.71M and
# 2.60M at 2 px, where the tiles' count costs more than their tests save (STE 0.163, 0.210);
# arena 0.98M at 8 px, 0.79M at 4 px with the planes. Courtyard shades 187,420 quads at 8 px,
# 202,853 at 4 and 232,939 at 2 (the walk's order); subd and arena the same at every size.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/raster_bounds.yaml --jobs 2 --out out/sweeps/raster_bounds
#   .venv/bin/python -m blursim plot timing out/sweeps/raster_bounds  # per-unit busy/starved/blocked
name: raster_bounds
base: ../base.yaml
set:
  frame.width: 640
  frame.height: 360
  frame.spp: 16
  shading.mode: ds
  cache.capacity_quads: 1024
  timing.mode: cycle
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  raster.tile_size: [2, 4, 8, 16]
  raster.edge_bounds: [false, true]
