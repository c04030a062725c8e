description: a moving, spinning sphere with a tapered shutter
instances:
  - name: ball
    shape: {kind: sphere, tessellation: 3, radius: 0.4}
    transform: {translation: [0, 0.5, 0], rotation: [10, 20, 30], scale: [1, 1, 1]}
    velocity: [2, 0, 0]
    angular_velocity: {axis: [0, 0, 1], degrees_per_second: 900}
    material: {shader: pattern, pattern_frequency: 4, alu_ops_per_quad: 32}
camera: {position: [0, 1, 4], target: [0, 0.5, 0], position_close: [0.1, 1, 4], width: 40, height: 30, spp: 8}
shutter: {open: 0, close: 0.02, shape: tapered_box, taper: 0.25}
light: {direction: [0.3, 1, 0.5], color: [1, 1, 1], ambient: [0.1, 0.1, 0.1]}
background: [0.1, 0.2, 0.3]
