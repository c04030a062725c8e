blursim_test(test_stats SOURCES test_registry.cpp test_stats_writer.cpp DEPS blursim_core)
