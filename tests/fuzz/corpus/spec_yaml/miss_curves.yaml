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
axes:
  shading.mode: [ds, aas]
  cache.capacity_quads: [16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384]
share_rasterization: true
