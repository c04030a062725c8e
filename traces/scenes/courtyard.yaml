description: >
  Citadel-like stand-in: a large, textured, static environment (nine copies of the depth-of-field
  circuit-board set, 19.5 m across, between patterned walls), seen by a camera that dollies
  forward and pans right during the shutter; a thin lens focused mid-depth.
instances:
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [-6.5, 0, -6.5]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [0, 0, -6.5]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [6.5, 0, -6.5]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [-6.5, 0, 0], rotation: [0, 90, 0]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [0, 0, 0], rotation: [0, 180, 0]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [6.5, 0, 0], rotation: [0, 270, 0]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [-6.5, 0, 6.5]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [0, 0, 6.5], rotation: [0, 90, 0]}}
  - {gltf: ../assets/DepthOfFieldExample/DepthOfFieldExample.glb, transform: {translation: [6.5, 0, 6.5]}}
  # The walls of the courtyard: finely striped (the pattern shader) so that shading detail matters.
  - name: wall_back
    shape: {kind: grid, tessellation: 24, size: [19.5, 6]}
    transform: {translation: [0, 3, -9.75], rotation: [90, 0, 0]}
    material: {shader: pattern, base_color: [0.75, 0.7, 0.6, 1], pattern_frequency: 24}
  - name: wall_left
    shape: {kind: grid, tessellation: 24, size: [19.5, 6]}
    transform: {translation: [-9.75, 3, 0], rotation: [90, 0, -90]}
    material: {shader: pattern, base_color: [0.6, 0.65, 0.75, 1], pattern_frequency: 24}
  - name: wall_right
    shape: {kind: grid, tessellation: 24, size: [19.5, 6]}
    transform: {translation: [9.75, 3, 0], rotation: [90, 0, 90]}
    material: {shader: pattern, base_color: [0.7, 0.75, 0.6, 1], pattern_frequency: 24}
camera:
  position: [0, 2.6, 11]
  target: [0, 0.6, 0]
  position_close: [0.25, 2.58, 10.6]
  target_close: [0.35, 0.6, 0]
  fov_degrees: 55
  near: 0.1
  width: 1280
  height: 720
  spp: 16
lens:
  focal_length: 0.05
  f_number: 1.4
  focus_distance: 11
shutter: {open: 0, close: 0.0208333}
light: {direction: [0.4, 1, 0.3], color: [1, 0.97, 0.9], ambient: [0.15, 0.15, 0.18]}
background: [0.35, 0.45, 0.6]
