add_subdirectory(kernel)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(pipeline)

# Everything the command, the tests and the benchmarks link.
add_library(blursim_core INTERFACE)
target_link_libraries(blursim_core INTERFACE blursim_kernel blursim_config blursim_io blursim_pipeline blursim_traces blursim_import blursim_cache blursim_raster blursim_shaders blursim_resolve blursim_geometry blursim_shading)

add_subdirectory(cli)
