name: cache_organisation
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  frame.spp: 4
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
axes:
  shading.mode: [ds, aas]
  cache.capacity_quads: [64, 1024]
  cache.ways: [1, 2, 4, 8, 16, 0]
  cache.policy: [lru, fifo, random, plru]
share_rasterization: true
