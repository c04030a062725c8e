description: A static, pinhole scene (no motion, no defocus) for equivalence tests.
instances:
  - {shape: {kind: grid, tessellation: 8, size: [4, 4]}, material: {shader: pattern, pattern_frequency: 4}}
  - {gltf: ../../assets/basic/cube/cube.gltf, transform: {translation: [0, 0.6, 0], scale: [0.5, 0.5, 0.5], rotation: [0, 30, 0]}}
  - {gltf: ../../assets/basic/sphere/sphere.gltf, transform: {translation: [1.2, 0.5, 0.4], scale: [0.4, 0.4, 0.4]}}
camera: {position: [0, 2, 4], target: [0, 0.3, 0], width: 160, height: 90, spp: 4}
