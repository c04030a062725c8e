# Does decoupled shading keep the shading rate flat as the visibility samples per pixel grow?
#
# Varies frame.spp (1, 4, 16 and 64 visibility samples per pixel; 64 is the simulator's maximum) for
# supersampled shading (every covered sample shaded), DS with a 1,024-quad cache and AAS with a
# 64-quad cache, on the three benchmark scenes at 320x180, functional: 4 x 3 x 3 = 36 points of
# 0.3-17 s. Supersampling's shading rate (shading.rate, shader invocations per pixel) grows in
# proportion to the samples (courtyard: 1.15 at 1 spp, 73.7 at 64). DS and AAS shade each 2x2 quad
# of their grid once, however many samples hit it, so theirs grows far less and flattens out as the
# samples reach every quad a blurred triangle can touch (DS on courtyard: 1.93, 3.26, 4.78, 6.09).
# Each DS and AAS point is compared with the supersampled image of its own spp (error.rmse,
# error.flip). The points are named so that the shading-rate figure shows one bar per configuration
# and spp.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/samples_per_pixel.yaml --jobs 2 --out out/sweeps/samples_per_pixel
#   .venv/bin/python -m blursim plot shading-rate out/sweeps/samples_per_pixel
name: samples_per_pixel
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
points:
  supersample, 1 spp: {shading.mode: supersample, cache.capacity_quads: null, frame.spp: 1}
  supersample, 4 spp: {shading.mode: supersample, cache.capacity_quads: null, frame.spp: 4}
  supersample, 16 spp: {shading.mode: supersample, cache.capacity_quads: null, frame.spp: 16}
  supersample, 64 spp: {shading.mode: supersample, cache.capacity_quads: null, frame.spp: 64}
  DS 1k, 1 spp: {shading.mode: ds, cache.capacity_quads: 1024, frame.spp: 1}
  DS 1k, 4 spp: {shading.mode: ds, cache.capacity_quads: 1024, frame.spp: 4}
  DS 1k, 16 spp: {shading.mode: ds, cache.capacity_quads: 1024, frame.spp: 16}
  DS 1k, 64 spp: {shading.mode: ds, cache.capacity_quads: 1024, frame.spp: 64}
  AAS 64, 1 spp: {shading.mode: aas, cache.capacity_quads: 64, frame.spp: 1}
  AAS 64, 4 spp: {shading.mode: aas, cache.capacity_quads: 64, frame.spp: 4}
  AAS 64, 16 spp: {shading.mode: aas, cache.capacity_quads: 64, frame.spp: 16}
  AAS 64, 64 spp: {shading.mode: aas, cache.capacity_quads: 64, frame.spp: 64}
