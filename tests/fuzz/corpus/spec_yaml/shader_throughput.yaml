name: shader_throughput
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
  - {shading.mode: [ds, aas], cache.capacity_quads: [1024, 64]}
axes:
  timing.shader.cores: [1, 2, 4, 12]
  timing.shader.simd_lanes: [4, 8, 16, 32]
