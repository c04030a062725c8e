// The functional statistics of MODEL.md §8, registered once with their units and meanings.
// Their definitions live here and in MODEL.md; the pipeline only counts.
#pragma once

#include "sim/kernel/stats.hpp"

namespace blursim::pipeline {

struct PipelineStats {
  explicit PipelineStats(stats::Registry& r);

  stats::Counter& frames;
  stats::Counter& pixels;
  stats::Counter& spp;
  stats::Counter& samples;
  stats::Counter& effects_motion;
  stats::Counter& effects_defocus;

  stats::Counter& triangles;
  stats::Counter& culled_near;
  stats::Counter& culled_offscreen;
  stats::Counter& culled_degenerate;
  stats::Counter& tiles;
  stats::Counter& sample_tests;
  stats::Counter& samples_skipped;
  stats::Counter& samples_covered;
  stats::Counter& samples_backfacing;
  stats::Counter& tests_2d;
  stats::Counter& tests_time;
  stats::Counter& tests_lens;
  stats::Counter& tests_5d;
  stats::Value& ste;

  stats::Counter& depth_passed;
  stats::Counter& depth_failed;

  stats::Counter& lookups;
  stats::Counter& quads_shaded;
  stats::Counter& invocations;
  stats::Value& rate;
  stats::Counter& unique_quads;
  stats::Value& reshade_factor;
  stats::Counter& helper_lanes;
  stats::Counter& ref_fallbacks;
  stats::Counter& ref_time_moved;

  stats::Counter& cache_hits;
  stats::Counter& cache_misses;
  stats::Counter& cache_evictions;
  stats::Value& cache_hit_rate;

  stats::Counter& aas_primitives;
  stats::Counter& aas_anisotropic;
  stats::Histogram& aas_spacing_par;
  stats::Histogram& aas_spacing_perp;
  stats::Counter& aas_motion_fallbacks;
  stats::Counter& aas_isotropic_fallbacks;
  stats::Counter& aas_setup_ops;
  stats::Value& aas_setup_ops_per_triangle;

  stats::Value& image_rmse;
  stats::Value& image_psnr;
};

}  // namespace blursim::pipeline
