# The hardware and algorithm models: no I/O, no clocks, no YAML. Filled by the pipeline issues.
add_subdirectory(geometry)
add_subdirectory(cache)
add_subdirectory(raster)
add_subdirectory(shaders)
add_subdirectory(resolve)
add_subdirectory(shading)
