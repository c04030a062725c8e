blursim_test(test_timed
  SOURCES
    test_timed_model.cpp
    test_timed_runs.cpp
  DEPS blursim_core)
