# The numerical stability suite (MODEL.md §5): the AAS setup and grid on hard cases and a seeded
# random sweep of extreme primitives, and the whole pipeline in AAS, CPS and texture-space modes on
# the same cases.
blursim_test(test_hardcases
  SOURCES
    test_grid_cases.cpp
    test_grid_sweep.cpp
    test_model_section5.cpp
    test_pipeline_cases.cpp
    test_cps_pipeline_cases.cpp
    test_tss_pipeline_cases.cpp
    test_pipeline_sweep.cpp
  DEPS blursim_core)
