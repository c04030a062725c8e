# Decoupled sampling (Ragan-Kelley et al. 2011) with a 1,024-quad LRU memoization cache at 16 spp
# on the courtyard scene: the DS side of the headline study. Pick another scene with
#   --set scene=traces/scenes/arena.yaml   (relative to the current folder on the command line)
include: base.yaml
shading:
  mode: ds
cache:
  capacity_quads: 1024
  policy: lru
