description: >
  A short sequence for tests: four frames at 24 frames per second of a camera strafing past a
  moving torus and a grid, through a thin lens; each frame's shutter is a 180-degree one.
frames: 4
frame_rate: 24
instances:
  - {shape: {kind: grid, tessellation: 8, size: [4, 4]}}
  - {gltf: ../../assets/basic/torus/torus.gltf, transform: {translation: [0.6, 0.6, 0], scale: [0.4, 0.4, 0.4]}, velocity: [-3, 0, 0]}
camera: {position: [0, 2, 4], target: [0, 0.3, 0], position_close: [0.1, 2, 4], target_close: [0.1, 0.3, 0], width: 96, height: 54, spp: 4}
lens: {aperture_radius: 0.04, focus_distance: 4}
