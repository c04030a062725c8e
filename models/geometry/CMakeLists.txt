# models/geometry: clip-space vertices over the shutter, the thin lens, screen mapping.
blursim_library(blursim_geometry SOURCES triangle5d.cpp DEPS glm::glm)
