description: >
  Hard cases of MODEL.md §3 in one small frame: a plane that passes through the camera plane
  during the shutter (vertices cross w = 0), motion far longer than the screen, a circle of
  confusion larger than the screen (an object almost on the lens, out of focus), slivers (a
  very thin torus), and the focal plane exactly through the vertices of a plane.
instances:
  - name: crosses_camera_plane
    shape: {kind: plane, size: [3, 3]}
    transform: {translation: [0, 0, 3.9], rotation: [90, 0, 0]}
    velocity: [0, 0, 24]
  - name: long_motion
    gltf: ../../assets/basic/cube/cube.gltf
    transform: {translation: [-20, 0, -2], scale: [0.3, 0.3, 0.3]}
    velocity: [2000, 0, 0]
  - name: huge_coc
    gltf: ../../assets/basic/sphere/sphere.gltf
    transform: {translation: [0.05, 0, 3.7], scale: [0.05, 0.05, 0.05]}
  - name: slivers
    shape: {kind: torus, tessellation: 64, major_radius: 1.0, minor_radius: 0.001}
    transform: {translation: [0, -0.5, 0]}
  - name: in_focus_plane
    shape: {kind: plane, size: [2, 2]}
    transform: {translation: [0, 0, 0], rotation: [90, 0, 0]}
camera: {position: [0, 0, 4], target: [0, 0, 0], width: 96, height: 64, spp: 4, near: 0.05}
lens: {aperture_radius: 0.2, focus_distance: 4}
