description: >
  Citadel-like fly-through, blur-heavy as the paper's frames are: the camera strafes sideways
  through a large, textured environment (nine copies of the depth-of-field circuit-board set
  between striped walls, 19.5 m across) while it turns towards the centre, through a wide
  aperture focused at mid-depth, for eight frames at 24 frames per second with a 180-degree
  shutter. The blur was chosen, not tuned: a strafe of 7 m/s and a turn of about 30 degrees
  per second (what a fly-through camera does), and a lens of 12 cm aperture radius (a very fast
  cinema lens at this scale) so that defocus is plainly visible in front of and behind the
  focal plane.
frames: 8
frame_rate: 24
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
  # Over one 1/48 s shutter: 0.146 m to the right (7 m/s) and the target 0.9 m further left,
  # a turn of about 0.6 degrees per shutter (30 degrees per second) at 8 m.
  position: [-3, 1.6, 7]
  position_close: [-2.854, 1.6, 7]
  target: [2, 0.8, -1]
  target_close: [1.95, 0.8, -1.05]
  fov_degrees: 60
  near: 0.1
  width: 1280
  height: 720
  spp: 16
lens:
  aperture_radius: 0.12
  focus_distance: 8
shutter: {open: 0, close: 0.0208333}
light: {direction: [0.4, 1, 0.3], color: [1, 0.97, 0.9], ambient: [0.15, 0.15, 0.18]}
background: [0.35, 0.45, 0.6]
