blursim_test(test_trace_format
  SOURCES
    test_damaged_files.cpp
    test_round_trip.cpp
    test_trace_command.cpp
    test_trace_summary.cpp
    test_versions.cpp
  DEPS blursim_core nlohmann_json::nlohmann_json)
