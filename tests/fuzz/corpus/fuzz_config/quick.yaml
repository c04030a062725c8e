# A small, fast run for trying things out and for tests: the static test scene at 160x90, 4 spp.
include: base.yaml
scene: scene.yaml
frame: {width: 160, height: 90, spp: 4}
