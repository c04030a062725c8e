add_subdirectory(kernel)
add_subdirectory(config)
add_subdirectory(io)

# Everything the command, the tests and the benchmarks link.
add_library(blursim_core INTERFACE)
target_link_libraries(blursim_core INTERFACE blursim_kernel blursim_traces)

add_subdirectory(cli)
