blursim_test(test_aas
  SOURCES
    test_aas_grid.cpp
    test_aas_hull_and_slab.cpp
    test_aas_setup.cpp
  DEPS blursim_shading)
