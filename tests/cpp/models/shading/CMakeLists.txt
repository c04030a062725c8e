blursim_test(test_shading
  SOURCES
    test_aas_grid.cpp
    test_aas_hull_and_slab.cpp
    test_aas_setup.cpp
    test_aas_setup_cost.cpp
    test_aas_split_grid.cpp
    test_cps_rate.cpp
    test_filter_bound.cpp
    test_filter_spectrum.cpp
    test_texture_space_grid.cpp
  DEPS blursim_shading)
