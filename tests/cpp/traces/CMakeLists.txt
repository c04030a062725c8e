blursim_test(test_traces
  SOURCES test_round_trip.cpp test_damaged_files.cpp test_versions.cpp test_trace_summary.cpp
          test_trace_command.cpp
  DEPS blursim_core nlohmann_json::nlohmann_json)
