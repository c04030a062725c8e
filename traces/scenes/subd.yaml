description: >
  SubD11-like stand-in: dense, finely tessellated surfaces whose triangles cover one to a few
  pixels, moving and spinning during the shutter, on a tessellated ground, with a skinned,
  running character (the glTF Fox, animation "Run", skinned on the CPU at both shutter times).
instances:
  - name: ground
    shape: {kind: grid, tessellation: 256, size: [16, 16]}
    material: {shader: pattern, base_color: [0.55, 0.5, 0.45, 1], pattern_frequency: 64}
  - name: torus
    shape: {kind: torus, tessellation: 192, major_radius: 1.1, minor_radius: 0.45}
    transform: {translation: [-1.6, 1.4, 0], rotation: [70, 0, 0]}
    angular_velocity: {axis: [0, 1, 0], degrees_per_second: 240}
    material: {shader: lambert, base_color: [0.8, 0.35, 0.25, 1]}
  - name: sphere
    shape: {kind: sphere, tessellation: 160, radius: 0.9}
    transform: {translation: [1.8, 1.0, -0.5]}
    velocity: [-6, 0, 0]
    material: {shader: pattern, base_color: [0.3, 0.5, 0.8, 1], pattern_frequency: 12}
  - name: fox
    gltf: ../assets/animated/Fox.glb
    animation: Run
    transform: {translation: [0.2, 0, 1.8], rotation: [0, 90, 0], scale: [0.018, 0.018, 0.018]}
    velocity: [3, 0, 0]
camera:
  position: [0, 2.4, 6.5]
  target: [0, 0.9, 0]
  fov_degrees: 50
  width: 1280
  height: 720
  spp: 16
lens: {aperture_radius: 0.004, focus_distance: 6.5}
shutter: {open: 0.3, close: 0.3208333}
light: {direction: [-0.3, 1, 0.6], ambient: [0.12, 0.12, 0.12]}
background: [0.2, 0.22, 0.25]
