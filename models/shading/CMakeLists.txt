# models/shading: shading space (reference triangle), shading grids (DS, AAS, AAS split, CPS,
# texture space), quad keys, filter spectrum bounds (f_S, f_A of MODEL.md §5; blursim_raster has
# the shutter and aperture shapes).
# The grids register themselves by name (PLUGINS: linked whole).
blursim_library(blursim_shading PLUGINS
  SOURCES reference_triangle.cpp aas_setup.cpp filter_spectrum.cpp ds_grid_builder.cpp
          aas_grid_builder.cpp aas_split_grid_builder.cpp cps_grid_builder.cpp
          texture_space_grid_builder.cpp
  DEPS blursim_geometry blursim_cache blursim_raster glm::glm)
