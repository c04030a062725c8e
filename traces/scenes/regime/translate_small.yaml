description: >
  Blur-regime map scene (configs/sweeps/blur_regime.yaml): a finely patterned plane filling the
  view, cut into triangles of about 8 px^2 at 640x360 (grid tessellation 174), that
  translates sideways, every point at the same speed (16 px per shutter at 640x360), through a lens focused beyond it (CoC radius about 4 px at 640x360). The sweep scales
  the motion and the defocus with effects.shutter_scale and effects.aperture_scale.
instances:
  - name: plane
    shape: {kind: grid, tessellation: 174, size: [8, 8]}
    transform: {rotation: [90, 0, 0]}
    velocity: [8.8, 0, 0]
    material: {shader: pattern, base_color: [0.7, 0.6, 0.45, 1], pattern_frequency: 40}
camera: {position: [0, 0, 5], target: [0, 0, 0], fov_degrees: 45, width: 640, height: 360, spp: 16}
lens: {aperture_radius: 0.092, focus_distance: 10}
shutter: {open: 0, close: 0.0208333}
light: {direction: [0, 0, 1], ambient: [0.2, 0.2, 0.2]}
background: [0.1, 0.1, 0.1]
