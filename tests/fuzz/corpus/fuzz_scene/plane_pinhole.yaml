description: one plane, pinhole, box shutter
instances:
  - {shape: {kind: plane, size: [2, 2]}, material: {shader: unlit, base_color: [1, 0, 0, 1]}}
camera: {position: [0, 2, 3], target: [0, 0, 0], width: 32, height: 18, spp: 4}
