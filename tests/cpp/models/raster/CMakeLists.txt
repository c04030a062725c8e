blursim_test(test_raster
  SOURCES
    test_batch_coverage.cpp
    test_bounds.cpp
    test_coverage_reference.cpp
    test_hard_cases.cpp
    test_sample_pattern.cpp
    test_shape_warp.cpp
    test_sobol.cpp
    test_time_lens_bounds.cpp
    test_watertight.cpp
  DEPS blursim_core)
