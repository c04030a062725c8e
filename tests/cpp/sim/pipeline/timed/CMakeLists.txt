blursim_test(test_timed
  SOURCES
    test_timed_model.cpp
    test_timed_runs.cpp
    test_pending_quads.cpp
  DEPS blursim_core)
