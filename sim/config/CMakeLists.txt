# sim/config: YAML -> typed config through schemas; validation; resolved-config dump. It links
# the libraries whose registries name the allowed values (cache.policy, shading.mode, resolve.filter).
blursim_library(blursim_config
  SOURCES schema.cpp scalar_parse.cpp suggest.cpp yaml_file.cpp config_loader.cpp run_schema.cpp
          scene_schema.cpp ineffective_keys.cpp shared_raster.cpp
  DEPS blursim_kernel blursim_traces blursim_cache blursim_shading blursim_resolve yaml-cpp nlohmann_json::nlohmann_json)
