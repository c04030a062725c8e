blursim_test(test_cli SOURCES test_cli_commands.cpp DEPS blursim_core)
