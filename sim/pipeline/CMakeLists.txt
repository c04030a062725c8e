# sim/pipeline: the functional driver and the timed units that wrap models/, wired from the config.
blursim_library(blursim_pipeline
  SOURCES run_statistics.cpp
  DEPS blursim_kernel)
