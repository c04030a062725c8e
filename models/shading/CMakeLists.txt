# models/shading: shading space (reference triangle), shading grids (DS, AAS), quad keys.
blursim_library(blursim_shading SOURCES reference_triangle.cpp aas_setup.cpp DEPS blursim_geometry blursim_cache glm::glm)
