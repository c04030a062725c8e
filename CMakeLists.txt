cmake_minimum_required(VERSION 3.25)
project(blursim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache, when installed, makes a rebuild after a branch switch or in a second work tree cheap.
find_program(BLURSIM_CCACHE ccache)
if(BLURSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${BLURSIM_CCACHE})
endif()

option(BLURSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BLURSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer harnesses (tests/fuzz); clang only, with the `fuzz` preset's sanitizer flags.
option(BLURSIM_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)

# Every dependency comes from the system (Debian packages); nothing is downloaded.
find_package(glm CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(zstd CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
# stb_image (libstb-dev), which tinygltf decodes textures with: the importer reads an image's
# header with it first, to refuse a size it would not allocate (traces/import/gltf_load.cpp).
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
add_library(stb::stb UNKNOWN IMPORTED)
set_target_properties(stb::stb PROPERTIES IMPORTED_LOCATION "${STB_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${STB_INCLUDE_DIR}")
# Host threads for the order-independent parts of a run (sim/kernel/threads.hpp): std::thread.
find_package(Threads REQUIRED)

include(cmake/BlursimTargets.cmake)
include(cmake/GitRevision.cmake)

add_subdirectory(traces)
add_subdirectory(models)
add_subdirectory(sim)

if(BLURSIM_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(BLURSIM_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
endif()
if(BLURSIM_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
