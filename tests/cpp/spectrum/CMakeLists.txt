blursim_test(test_spectrum
  SOURCES
    test_filter_spectrum.cpp
    test_filter_bound.cpp
    spectrum_reference.hpp
  DEPS blursim_shading)
