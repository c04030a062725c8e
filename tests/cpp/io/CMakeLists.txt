blursim_test(test_exr SOURCES test_exr.cpp DEPS blursim_core)
