description: A static scene through a thin lens focused on the middle object (defocus, no motion).
instances:
  - {shape: {kind: grid, tessellation: 8, size: [6, 6]}, material: {shader: pattern, pattern_frequency: 6}}
  - {gltf: ../../assets/basic/sphere/sphere.gltf, transform: {translation: [-1.2, 0.4, 1.5], scale: [0.4, 0.4, 0.4]}}
  - {gltf: ../../assets/basic/sphere/sphere.gltf, transform: {translation: [0, 0.4, 0], scale: [0.4, 0.4, 0.4]}}
  - {gltf: ../../assets/basic/sphere/sphere.gltf, transform: {translation: [1.2, 0.4, -1.5], scale: [0.4, 0.4, 0.4]}}
camera: {position: [0, 1.5, 4], target: [0, 0.4, 0], width: 160, height: 90, spp: 4}
lens: {aperture_radius: 0.15}
