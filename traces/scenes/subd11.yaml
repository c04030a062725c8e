description: >
  SubD11-like character, blur-heavy as the paper's frames are: the skinned glTF Fox (running,
  its "Run" clip skinned on the CPU at both shutter times), subdivided three times (each
  triangle split into 64: the tessellation key `subdivide`, 0 to 6 levels, sets the triangle
  size; at this framing 3 levels give triangles of about 1 to 64 px^2), running fast across a
  finely tessellated ground, close to the camera, through a lens focused on it. The blur was
  chosen, not tuned: a sprint of 8 m/s at 3 m from the camera and the clip's own leg motion,
  and a moderate aperture that keeps the fox in focus and softens the ground behind it.
instances:
  - name: ground
    shape: {kind: grid, tessellation: 128, size: [16, 16]}
    material: {shader: pattern, base_color: [0.55, 0.5, 0.45, 1], pattern_frequency: 48}
  - name: fox
    gltf: ../assets/animated/Fox.glb
    animation: Run
    subdivide: 3
    transform: {translation: [-0.3, 0, 0], rotation: [0, 90, 0], scale: [0.02, 0.02, 0.02]}
    velocity: [8, 0, 0]
camera:
  position: [0, 1.0, 3.2]
  target: [0, 0.7, 0]
  fov_degrees: 45
  width: 1280
  height: 720
  spp: 16
lens: {aperture_radius: 0.03, focus_distance: 3.2}
shutter: {open: 0.3, close: 0.3208333}
light: {direction: [-0.3, 1, 0.6], ambient: [0.12, 0.12, 0.12]}
background: [0.2, 0.22, 0.25]
