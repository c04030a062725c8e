# Pixel filters, the accumulation framebuffer and the resolve (MODEL.md §7).
blursim_library(blursim_resolve SOURCES
  framebuffer.cpp
  pixel_filter.cpp
  DEPS glm::glm)
