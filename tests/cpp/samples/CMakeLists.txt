blursim_test(test_samples
  SOURCES
    test_sample_pattern.cpp
    test_shape_warp.cpp
    test_sobol.cpp
  DEPS blursim_core)
