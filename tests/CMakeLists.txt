add_subdirectory(cpp)
# The numerical stability suite (a top-level folder, not one of tests/cpp's globbed suites). After
# cpp/, which defines blursim_test() and the BLURSIM_TEST_SUITES cache variable.
if(BLURSIM_TEST_SUITES STREQUAL "" OR "hardcases" IN_LIST BLURSIM_TEST_SUITES)
  add_subdirectory(hardcases)
endif()
