blursim_test(test_io SOURCES test_exr.cpp test_stats_writer.cpp DEPS blursim_core)
