# Pixel filters, the accumulation framebuffer and the resolve (MODEL.md §7).
# The filters register themselves by name (PLUGINS: linked whole).
blursim_library(blursim_resolve PLUGINS SOURCES
  framebuffer.cpp
  pixel_filter.cpp
  DEPS glm::glm)
