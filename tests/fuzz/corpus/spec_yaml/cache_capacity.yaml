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
share_rasterization: true
