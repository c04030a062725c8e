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
