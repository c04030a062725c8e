# Does AAS save more as the blur grows?
#
# Scales the blur of each benchmark scene: effects.aperture_scale multiplies the lens radius (so
# every circle of confusion) and effects.shutter_scale the shutter interval (so every vertex's
# motion over the frame), together at 0 (no blur: neither effect is simulated), 0.5, 1 (the scene as
# built) and 2, plus each effect alone at the scene's own amount (motion only: aperture 0; defocus
# only: shutter 0). DS with a 1,024-quad cache against AAS with a 64-quad cache, at 320x180 and 16
# spp, functional: 6 x 2 x 3 = 36 points of 0.5-9 s. Without blur AAS is DS (every triangle keeps
# the 1-px grid); the more a triangle moves, the coarser its AAS cells along the motion, so on arena
# the ratio of shaded quads AAS 64 / DS 1k falls from 1.00 (no blur) to 0.97, 0.75 and 0.52 (x2),
# and is 0.75 with motion only but 1.00 with defocus only. On courtyard (where AAS's coarser cells
# are offset by its 16 times smaller cache) and on subd (triangles of a pixel or less at this size)
# it stays within 0.95-1.04. The points are named so that the shading-rate figure shows one bar per
# configuration and blur.
#
#   .venv/bin/python -m blursim sweep configs/sweeps/blur_amount.yaml --jobs 2 --out out/sweeps/blur_amount
#   .venv/bin/python -m blursim plot shading-rate out/sweeps/blur_amount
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
