# What does binned rendering change in the caches, and what does it save in memory?
#
# Renders the frame whole (raster.bin_rows: 0, immediate mode) or in full-width bins of 16, 64 and
# 256 rows, each rasterized, shaded and resolved before the next with the triangles that reach it
# (MODEL.md §3). Images and every statistic the caches do not decide stay the same; the caches see
# the lookups bin by bin, so cache.hit_rate and shading.quads_shaded move, and
# sim.memory_estimate_bytes falls with the bin's height. DS with a 1,024-quad cache against AAS
# with a 64-quad cache (the headline pair), functional, on the three benchmark scenes at 640x360
# and 16 spp: 4 x 2 x 3 = 24 points of about a second. Numbers: configs/sweeps/README.md.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/binned_rendering.yaml --jobs 2 --out out/sweeps/binned_rendering
#   .venv/bin/python -m blursim plot shading-rate out/sweeps/binned_rendering  # quads per pixel per bin height
name: binned_rendering
base: ../base.yaml
set:
  frame.width: 640
  frame.height: 360
  frame.spp: 16
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  raster.bin_rows: [0, 16, 64, 256]
zip:
  - {shading.mode: [ds, aas], cache.capacity_quads: [1024, 64]}
