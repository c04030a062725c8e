# libFuzzer harnesses, one per parser that reads untrusted files (the `fuzz` preset; clang only).
# scripts/fuzz.sh builds and runs them; CTest runs each over its seed corpus and its regression
# inputs (regressions/<target>/: every finding, kept once fixed) without mutating.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BLURSIM_BUILD_FUZZERS needs clang (libFuzzer): use the `fuzz` preset")
endif()

add_custom_target(blursim_fuzzers)

function(blursim_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  blursim_target_options(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE BLURSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(blursim_fuzzers ${name})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz.${name}.inputs COMMAND ${name} -runs=0 -rss_limit_mb=1024
                                                -malloc_limit_mb=1024 -timeout=5 ${inputs})
endfunction()

blursim_fuzzer(fuzz_trace DEPS blursim_traces)
blursim_fuzzer(fuzz_config DEPS blursim_config)
blursim_fuzzer(fuzz_scene DEPS blursim_config blursim_import)
blursim_fuzzer(fuzz_gltf DEPS blursim_import)
blursim_fuzzer(fuzz_exr DEPS blursim_io)
