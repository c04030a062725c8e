blursim_test(test_cli SOURCES test_cli_commands.cpp test_strict.cpp DEPS blursim_core)
