# The `blursim` executable. Command files are compiled straight into it (not a static library),
# so their self-registration (command_registry.hpp) is never dropped by the linker.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(blursim ${command_sources})
blursim_target_options(blursim)
target_link_libraries(blursim PRIVATE blursim_core CLI11::CLI11)
