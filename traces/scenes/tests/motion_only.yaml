description: Moving and spinning objects through a pinhole camera (motion blur, no defocus).
instances:
  - {shape: {kind: grid, tessellation: 8, size: [4, 4]}}
  - {gltf: ../../assets/basic/cube/cube.gltf, transform: {translation: [-0.8, 0.6, 0], scale: [0.5, 0.5, 0.5]}, velocity: [40, 0, 0]}
  - {gltf: ../../assets/basic/torus/torus.gltf, transform: {translation: [1, 0.6, 0], scale: [0.4, 0.4, 0.4]}, angular_velocity: {axis: [0, 0, 1], degrees_per_second: 2000}}
camera: {position: [0, 2, 4], target: [0, 0.3, 0], width: 160, height: 90, spp: 4}
