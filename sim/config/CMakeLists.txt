# sim/config: YAML -> typed config through schemas; validation; resolved-config dump.
blursim_library(blursim_config
  SOURCES schema.cpp scalar_parse.cpp suggest.cpp yaml_file.cpp config_loader.cpp run_schema.cpp
          scene_schema.cpp
  DEPS blursim_kernel blursim_traces blursim_cache yaml-cpp nlohmann_json::nlohmann_json)
