blursim_test(test_resolve
  SOURCES
    test_framebuffer.cpp
    test_pixel_filter.cpp
  DEPS blursim_core)
