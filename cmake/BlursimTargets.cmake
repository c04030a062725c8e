# blursim_target_options(<target>): the warnings and language settings of our own code.
# Third-party headers come in as SYSTEM includes, so -Werror applies to our code only.
function(blursim_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
    -Wimplicit-fallthrough -Werror
    # No fused multiply-add contraction: results must not depend on the compiler's choice, and
    # shared triangle edges must evaluate to exact negatives of each other (watertightness).
    -ffp-contract=off
    # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# blursim_library(<name> [PLUGINS] SOURCES ... DEPS ...): a static library of our own code.
# PLUGINS: its files register implementations by name (models/common/registry.hpp) and nothing
# references them otherwise, so whoever links <name> gets the whole archive (the linker would
# drop those files from a plain static library). <name> is then an interface target over the
# archive <name>_archive.
function(blursim_library name)
  cmake_parse_arguments(ARG "PLUGINS" "" "SOURCES;DEPS" ${ARGN})
  set(archive ${name})
  if(ARG_PLUGINS)
    set(archive ${name}_archive)
  endif()
  add_library(${archive} STATIC ${ARG_SOURCES})
  blursim_target_options(${archive})
  target_link_libraries(${archive} PUBLIC ${ARG_DEPS})
  if(ARG_PLUGINS)
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${archive}>")
  endif()
endfunction()
