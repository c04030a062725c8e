blursim_test(test_timed
  SOURCES
    test_timed_model.cpp
    test_timed_runs.cpp
    test_pending_quads.cpp
    test_completion_wheel.cpp
    test_setup_and_shader_cost.cpp
  DEPS blursim_core)
