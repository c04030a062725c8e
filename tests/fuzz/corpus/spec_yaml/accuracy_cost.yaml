name: accuracy_cost
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  output.heatmap: true
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  frame.spp: [1, 4, 16, 64]
  timing.mode: [functional, cycle]
zip:
  - {shading.mode: [supersample, ds, ds, aas], cache.capacity_quads: [null, 1024, 64, 64]}
