#include "sim/pipeline/blur_regime_stats.hpp"

#include <string>

namespace blursim::pipeline {

namespace {

std::array<stats::Value*, 4> quantile_values(stats::Registry& r, const std::string& name,
                                             const std::string& unit, const std::string& what) {
  std::array<stats::Value*, 4> out{};
  const char* const parts[] = {"p10", "p50", "p90", "max"};
  const char* const words[] = {"10th percentile", "median", "90th percentile", "maximum"};
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = &r.value("frame.blur." + name + "." + parts[i], unit,
                      std::string("first frame: ") + words[i] + " over its triangles of " + what);
  return out;
}

void set_quantiles(const std::array<stats::Value*, 4>& values, const traces::Quantiles& q) {
  values[0]->set(q.p10);
  values[1]->set(q.p50);
  values[2]->set(q.p90);
  values[3]->set(q.max);
}

}  // namespace

BlurRegimeStats::BlurRegimeStats(stats::Registry& r)
    : triangles(r.value("frame.blur.triangles", "triangles",
                        "first frame: triangles whose vertices are all beyond the near plane at "
                        "both shutter ends, over which frame.blur.* are taken")),
      motion(quantile_values(r, "motion_px", "px",
                             "the mean screen motion of its vertices over the shutter")),
      coc(quantile_values(r, "coc_px", "px",
                          "the circle-of-confusion radius at its mean depth over the shutter")),
      area(quantile_values(r, "area_px2", "px^2", "its screen area at mid-shutter")),
      motion_area_median(r.value("frame.blur.motion_px_area_median", "px",
                                 "first frame: the motion that half of the triangles' on-screen "
                                 "area has at most (the motion of a typical drawn pixel)")),
      coc_area_median(r.value("frame.blur.coc_px_area_median", "px",
                              "first frame: the CoC radius that half of the triangles' "
                              "on-screen area has at most")) {}

void BlurRegimeStats::set(const traces::BlurRegime& regime) {
  triangles.set(static_cast<double>(regime.triangles));
  set_quantiles(motion, regime.motion_px);
  set_quantiles(coc, regime.coc_px);
  set_quantiles(area, regime.area_px2);
  motion_area_median.set(regime.motion_px_area_median);
  coc_area_median.set(regime.coc_px_area_median);
}

}  // namespace blursim::pipeline
