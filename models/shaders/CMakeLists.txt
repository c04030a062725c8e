# Shader programs and texture sampling with the mip LOD from the shading grid's derivatives
# (MODEL.md §4).
blursim_library(blursim_shaders SOURCES
  mip_texture.cpp
  pattern.cpp
  shader.cpp
  srgb.cpp
  DEPS blursim_traces glm::glm)
