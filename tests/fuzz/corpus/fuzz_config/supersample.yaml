# Supersampled shading: every covered visibility sample shaded at its own point. The reference
# that image errors are measured against; no memoization cache.
include: base.yaml
shading:
  mode: supersample
