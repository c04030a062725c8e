# What does splitting the raster pipeline into several units, each with its own cache, cost in
# shading and buy in cycles?
#
# Varies the number of raster units (cache.raster_units: 1, 2, 4, 8) and the side of the screen
# tiles they own (cache.unit_tile_px: 16 and 64 px), sort-last: the screen tiles are interleaved
# across the units, and each unit has its own rasterizer, depth unit, mapper and a cache of
# cache.capacity_quads; setup, the shader array and the ROP stay shared. A quad whose samples
# fall in the tiles of two units is shaded once in each of their caches, so shading.quads_shaded
# rises and cache.hit_rate falls with the units (more with small tiles, which more triangles
# straddle), while the units rasterize in parallel, so cycles.total falls until a shared unit
# (setup for AAS, the ROP or input assembler for DS) or the imbalance between the units limits it
# (large tiles balance the load worse). DS with a 1,024-quad and AAS with a 64-quad cache per
# unit, timing.mode: cycle, on the three benchmark scenes at 640x360 and 16 spp: (1 + 3 x 2) x 2
# x 3 = 42 points of 10-25 s. DS on courtyard with eight units on 16-px tiles shades 53% more quads than
# with one (285,975 against 187,420) in 2.4 times fewer cycles (0.86M against 2.03M); on 64-px
# tiles 7% more quads in 1.4 times fewer cycles.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/raster_units.yaml --jobs 2 --out out/sweeps/raster_units
#   .venv/bin/python -m blursim plot timing out/sweeps/raster_units  # per-unit busy/starved/blocked
name: raster_units
base: ../base.yaml
set:
  frame.width: 640
  frame.height: 360
  frame.spp: 16
  cache.policy: lru
  cache.ways: 0
  timing.mode: cycle
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
zip:
  # one unit owns every tile, so it has no tile size (null: the base's, which means nothing there)
  - {cache.raster_units: [1, 2, 2, 4, 4, 8, 8], cache.unit_tile_px: [null, 16, 64, 16, 64, 16, 64]}
  - {shading.mode: [ds, aas], cache.capacity_quads: [1024, 64]}
