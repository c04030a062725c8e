blursim_test(test_coverage
  SOURCES
    test_batch_coverage.cpp
    test_bounds.cpp
    test_coverage_reference.cpp
    test_hard_cases.cpp
    test_watertight.cpp
  DEPS blursim_core)
