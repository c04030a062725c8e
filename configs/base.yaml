# The base every bundled config and study includes: the defaults of MODEL.md, written out where a
# study varies them, so a reader sees them in one place. `blursim info` documents every key. The
# cache keys are left to the configs and points that use a cache (ds_1k.yaml, the sweeps): given
# here they would warn in supersample mode, which has no cache (MODEL.md §13).
scene: ../traces/scenes/courtyard.yaml
seed: 1
frame:
  spp: 16
shading:
  mode: ds
