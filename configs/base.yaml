# The base every bundled config and study includes: the defaults of MODEL.md, written out where a
# study varies them, so a reader sees them in one place. `blursim info` documents every key.
scene: ../traces/scenes/courtyard.yaml
seed: 1
frame:
  spp: 16
shading:
  mode: ds
cache:
  capacity_quads: 1024
  ways: 0
  policy: lru
