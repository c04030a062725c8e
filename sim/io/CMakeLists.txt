# sim/io: OpenEXR images, JSON/CSV statistics with provenance (later: per-pixel maps, timelines).
blursim_library(blursim_io
  SOURCES image_exr.cpp image_compare.cpp stats_writer.cpp provenance.cpp frame_counters.cpp
  DEPS blursim_kernel blursim_config OpenEXR::OpenEXR OpenEXR::OpenEXRCore nlohmann_json::nlohmann_json)
