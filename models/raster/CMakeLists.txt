# Rasterization models (MODEL.md §2, §3): sample patterns and shape warps; coverage and traversal.
blursim_library(blursim_raster
  SOURCES
    sample_pattern.cpp
    shape_warp.cpp
    concentric_disk_avx2.cpp
    coverage.cpp
    bounds.cpp
    time_lens_bounds.cpp
    traversal.cpp
  DEPS blursim_geometry glm::glm)
