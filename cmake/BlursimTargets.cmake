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

# blursim_library(<name> SOURCES ... DEPS ...): a static library of our own code.
function(blursim_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  blursim_target_options(${name})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()
