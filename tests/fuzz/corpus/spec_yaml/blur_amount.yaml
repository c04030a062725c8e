name: blur_amount
base: ../base.yaml
set:
  frame.width: 320
  frame.height: 180
  frame.spp: 16
  cache.policy: lru
  cache.ways: 0
scenes:
  - ../../traces/scenes/courtyard.yaml
  - ../../traces/scenes/subd.yaml
  - ../../traces/scenes/arena.yaml
points:
  DS 1k, no blur: {shading.mode: ds, cache.capacity_quads: 1024,
                   effects.aperture_scale: 0, effects.shutter_scale: 0}
  DS 1k, blur x0.5: {shading.mode: ds, cache.capacity_quads: 1024,
                     effects.aperture_scale: 0.5, effects.shutter_scale: 0.5}
  DS 1k, blur x1: {shading.mode: ds, cache.capacity_quads: 1024,
                   effects.aperture_scale: 1, effects.shutter_scale: 1}
  DS 1k, blur x2: {shading.mode: ds, cache.capacity_quads: 1024,
                   effects.aperture_scale: 2, effects.shutter_scale: 2}
  DS 1k, motion only: {shading.mode: ds, cache.capacity_quads: 1024,
                       effects.aperture_scale: 0, effects.shutter_scale: 1}
  DS 1k, defocus only: {shading.mode: ds, cache.capacity_quads: 1024,
                        effects.aperture_scale: 1, effects.shutter_scale: 0}
  AAS 64, no blur: {shading.mode: aas, cache.capacity_quads: 64,
                    effects.aperture_scale: 0, effects.shutter_scale: 0}
  AAS 64, blur x0.5: {shading.mode: aas, cache.capacity_quads: 64,
                      effects.aperture_scale: 0.5, effects.shutter_scale: 0.5}
  AAS 64, blur x1: {shading.mode: aas, cache.capacity_quads: 64,
                    effects.aperture_scale: 1, effects.shutter_scale: 1}
  AAS 64, blur x2: {shading.mode: aas, cache.capacity_quads: 64,
                    effects.aperture_scale: 2, effects.shutter_scale: 2}
  AAS 64, motion only: {shading.mode: aas, cache.capacity_quads: 64,
                        effects.aperture_scale: 0, effects.shutter_scale: 1}
  AAS 64, defocus only: {shading.mode: aas, cache.capacity_quads: 64,
                         effects.aperture_scale: 1, effects.shutter_scale: 0}
