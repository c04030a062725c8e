# How sensitive is AAS to its [choice] constants (MODEL.md §5)?
#
# Varies the spectrum threshold aas.epsilon, the shutter shape (a box, or a box with linear ramps
# of a quarter of the shutter at each end) and the coarsest spacing aas.max_spacing, on the three
# benchmark scenes at 640x360 and 16 spp, with a 64-quad cache; the DS points with 1,024 and 64
# quads and the supersampled reference come from the explicit points. A smaller epsilon keeps more
# of the spectrum (finer grids, more shading, sharper shading); a tapered shutter has a spectrum
# that falls off faster, so the same epsilon gives coarser grids along the motion.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/aas_sensitivity.yaml --out out/sweeps/aas_sensitivity
name: aas_sensitivity
base: ../base.yaml
set:
  frame.width: 640
  frame.height: 360
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  shading.mode: [aas]
  cache.capacity_quads: [64]
  sampling.shutter_shape: [box, tapered_box]
  aas.epsilon: [0.05, 0.1, 0.2, 0.3]
  aas.max_spacing: [4, 8, 16]
points:
  - {shading.mode: supersample, cache.capacity_quads: null, sampling.shutter_shape: box, aas.epsilon: null, aas.max_spacing: null}
  - {shading.mode: ds, sampling.shutter_shape: box, aas.epsilon: null, aas.max_spacing: null, cache.capacity_quads: 1024}
  - {shading.mode: ds, sampling.shutter_shape: box, aas.epsilon: null, aas.max_spacing: null, cache.capacity_quads: 64}
