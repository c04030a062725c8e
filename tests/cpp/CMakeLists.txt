# One folder per source folder (models/cache/, sim/config/, traces/import/, ...), each with its own
# CMakeLists.txt that calls blursim_test(); a new suite is a new folder, with no shared list to edit.
function(blursim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  blursim_target_options(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    BLURSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BLURSIM_BINARY="$<TARGET_FILE:blursim>")
  add_dependencies(${name} blursim)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# BLURSIM_TEST_SUITES (e.g. "sim/config;models/cache") limits a build to some suites while working
# on them; a suite is named by its folder under tests/cpp, which mirrors the source folder it tests.
set(BLURSIM_TEST_SUITES "" CACHE STRING "Test suite folders to build, relative to tests/cpp (empty: all)")
file(GLOB_RECURSE suite_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT suite_lists)
foreach(list_file IN LISTS suite_lists)
  get_filename_component(dir ${list_file} DIRECTORY)
  file(RELATIVE_PATH suite ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  if(BLURSIM_TEST_SUITES STREQUAL "" OR suite IN_LIST BLURSIM_TEST_SUITES)
    add_subdirectory(${dir})
  endif()
endforeach()
