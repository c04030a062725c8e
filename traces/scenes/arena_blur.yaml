description: >
  Arena-like, blur-heavy as the paper's frames are: the arena's ships, cakes, aliens, knots and
  teapots flying and spinning in every direction over the tiled floor, the camera panning to
  follow, now through a wide aperture (10 cm radius, against the arena scene's 1.5 cm) focused
  on the middle of the action at 11 m, so that the near floor and the far objects are strongly
  defocused while the fastest objects streak across the frame. Only the lens differs from
  arena.yaml: the motion was strong there already.
instances:
  - name: floor
    shape: {kind: grid, tessellation: 64, size: [30, 30]}
    material: {shader: pattern, base_color: [0.5, 0.5, 0.55, 1], pattern_frequency: 30}
  - {gltf: ../assets/kenney/ship/craft_speederD.gltf, transform: {translation: [-4, 1.5, 0], rotation: [0, 90, 0]}, velocity: [30, 0, 0]}
  - {gltf: ../assets/kenney/ship/craft_speederD.gltf, transform: {translation: [3, 2.5, -3], rotation: [0, -90, 10]}, velocity: [-40, 0, 5]}
  - {gltf: ../assets/kenney/ship/craft_speederD.gltf, transform: {translation: [0, 1, 2], rotation: [0, 0, 0]}, velocity: [0, 0, 35], angular_velocity: {axis: [0, 0, 1], degrees_per_second: 720}}
  - {gltf: ../assets/kenney/ship/craft_speederD.gltf, transform: {translation: [-2, 3.5, -6]}, velocity: [10, 8, -20]}
  - {gltf: ../assets/kenney/ship/craft_speederD.gltf, transform: {translation: [5, 1.2, 1], rotation: [0, 180, 0]}, velocity: [-15, 0, -25]}
  - {gltf: ../assets/kenney/AlienCake/cakeBirthday.glb, transform: {translation: [-1, 0, -1], scale: [3, 3, 3]}, angular_velocity: {axis: [0, 1, 0], degrees_per_second: 900}}
  - {gltf: ../assets/kenney/AlienCake/alien.glb, transform: {translation: [1.5, 1.4, 0.5], scale: [2.5, 2.5, 2.5]}, velocity: [0, 12, 0], angular_velocity: {axis: [1, 0, 0], degrees_per_second: 600}}
  - {gltf: ../assets/kenney/AlienCake/alien.glb, transform: {translation: [-3, 1.4, 2], scale: [2.5, 2.5, 2.5]}, velocity: [8, 0, 8]}
  - {gltf: ../assets/khronos-vulkan-samples/torusknot.gltf, transform: {translation: [4, 2.5, -5], scale: [0.05, 0.05, 0.05]}, angular_velocity: {axis: [1, 1, 0], degrees_per_second: 1200}, material: {shader: pattern, pattern_frequency: 20}}
  - {gltf: ../assets/khronos-vulkan-samples/teapot.gltf, transform: {translation: [-5, 1, -4], scale: [0.04, 0.04, 0.04]}, velocity: [0, 0, 20], angular_velocity: {axis: [0, 1, 0], degrees_per_second: -800}}
  - {name: ball, shape: {kind: sphere, tessellation: 32, radius: 0.6}, transform: {translation: [2.5, 0.6, 3]}, velocity: [-18, 0, -6], material: {shader: pattern, pattern_frequency: 6, base_color: [0.7, 0.4, 0.8, 1]}}
  - {name: ring, shape: {kind: torus, tessellation: 32, major_radius: 0.8, minor_radius: 0.25}, transform: {translation: [0, 4, -8]}, velocity: [-12, -6, 0], angular_velocity: {axis: [0, 1, 1], degrees_per_second: 500}, material: {base_color: [0.9, 0.8, 0.3, 1]}}
camera:
  position: [0, 4, 12]
  target: [-0.2, 1.5, 0]
  target_close: [0.2, 1.5, 0]
  fov_degrees: 55
  width: 1280
  height: 720
  spp: 16
lens: {aperture_radius: 0.1, focus_distance: 11}
shutter: {open: 0, close: 0.0208333}
light: {direction: [0.2, 1, 0.4], ambient: [0.15, 0.15, 0.15]}
background: [0.1, 0.1, 0.15]
