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
  - {cache.raster_units: [1, 2, 2, 4, 4, 8, 8], cache.unit_tile_px: [null, 16, 64, 16, 64, 16, 64]}
  - {shading.mode: [ds, aas], cache.capacity_quads: [1024, 64]}
