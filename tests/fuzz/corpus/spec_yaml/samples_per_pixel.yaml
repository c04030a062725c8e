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
