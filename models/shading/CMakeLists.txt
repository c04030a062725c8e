# models/shading: shading space (reference triangle), shading grids (DS; AAS next), quad keys.
blursim_library(blursim_shading SOURCES reference_triangle.cpp DEPS blursim_geometry blursim_cache glm::glm)
