# sim/pipeline: the functional driver and the timed units (timed/, on sim/kernel) that wrap
# models/, wired from the config.
blursim_library(blursim_pipeline
  SOURCES run_statistics.cpp pipeline_stats.cpp functional_pipeline.cpp blur_scale.cpp
          model_settings.cpp sample_buffers.cpp memory_estimate.cpp raster_loop.cpp skip_test.cpp
          gather_row.cpp
          streamed_resolve.cpp variant_resolve.cpp blur_regime_stats.cpp
          shading_mapper.cpp
          timed/timing_params.cpp timed/timeline.cpp timed/input_assembler.cpp
          timed/setup_unit.cpp timed/rasterizer_unit.cpp timed/depth_unit.cpp timed/mapper.cpp
          timed/shader_array.cpp timed/rop.cpp timed/timed_pipeline.cpp
  DEPS blursim_kernel blursim_config blursim_io blursim_geometry blursim_raster blursim_shading
       blursim_cache blursim_shaders blursim_resolve)
