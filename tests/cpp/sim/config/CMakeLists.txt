blursim_test(test_config
  SOURCES
    test_config_errors.cpp
    test_ineffective_keys.cpp
    test_includes_overrides.cpp
    test_resolved_roundtrip.cpp
    test_schema_parsing.cpp
    test_suggest.cpp
  DEPS blursim_core)
