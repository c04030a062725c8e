description: a torus and a grid behind a thin lens
instances:
  - {shape: {kind: torus, tessellation: 3, major_radius: 0.5, minor_radius: 0.15}, transform: {quaternion: [0, 0, 0, 1]}}
  - {shape: {kind: grid, tessellation: 2, size: [4, 4]}}
camera: {position: [0, 1, 3], target: [0, 0, 0], fov_degrees: 50, near: 0.05, width: 24, height: 24, spp: 16}
lens: {focal_length: 0.05, f_number: 2, focus_distance: 2.5, aperture_shape: tapered_disk, aperture_taper: 0.5}
