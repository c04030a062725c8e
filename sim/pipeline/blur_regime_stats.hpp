// frame.blur.*: the blur regime of a run's first frame at the size it is rendered at
// (traces::blur_regime, MODEL.md §8.1): per-triangle quantiles of screen motion, CoC radius and
// area, and the area-weighted medians of motion and CoC. Values describing the input, so that
// a study's tables can place every scene on the blur-regime map.
#pragma once

#include <array>

#include "sim/kernel/stats.hpp"
#include "traces/format/trace_summary.hpp"

namespace blursim::pipeline {

struct BlurRegimeStats {
  explicit BlurRegimeStats(stats::Registry& r);
  void set(const traces::BlurRegime& regime);

  stats::Value& triangles;
  std::array<stats::Value*, 4> motion, coc, area;  // p10, p50, p90, max
  stats::Value& motion_area_median;
  stats::Value& coc_area_median;
};

}  // namespace blursim::pipeline
