description: the bundled cube, animated none, with its own material overridden
instances:
  - {gltf: cube.gltf, gltf_scene: 0, animation: none, material: {override_gltf: true, base_color: [0, 1, 0, 1]}, velocity: [1, 0, 0]}
camera: {position: [0, 2, 4], target: [0, 0, 0], width: 16, height: 16, spp: 1}
lens: {aperture_radius: 0.02}
