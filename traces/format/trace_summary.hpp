// What a frame holds, in numbers a person can judge a trace by (`blursim trace info`): counts, and
// the range of motion and defocus blur in pixels from the screen mapping and the circle of
// confusion of MODEL.md §1.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "traces/format/trace.hpp"

namespace blursim::traces {

// Screen displacement |s(1) − s(0)| over the vertices with w > near at both t = 0 and t = 1.
struct MotionBounds {
  std::uint64_t vertices = 0;  // vertices that count
  double max_px = 0.0;
  double mean_px = 0.0;
};

// |φ(w)| over the vertex positions (t = 0 and t = 1 separately) with w > near.
struct CocBounds {
  std::uint64_t positions = 0;
  double min_px = 0.0;
  double max_px = 0.0;
};

// Nearest-rank quantiles of a set of values: the value at index ⌊q·(n − 1)⌋ of the sorted set.
struct Quantiles {
  double p10 = 0.0, p50 = 0.0, p90 = 0.0, max = 0.0;
};

// The blur regime of a frame, per triangle, over the triangles whose vertices are all beyond the
// near plane at both shutter ends and whose three values are finite (the paper's terms: how far
// things move and how defocused they are against how big the triangles are):
// - motion: the mean over its vertices of the screen displacement |s(1) − s(0)| at the lens
//   centre, px per shutter;
// - CoC: |φ(w̄)|, the circle-of-confusion radius at the mean w of its vertices over the shutter, px;
// - area: its screen area at mid-shutter (clip positions at t = ½, lens centre), px².
// The area-weighted medians are the motion and CoC that half of the triangles' mid-shutter area
// within the viewport (every triangle drawn, hidden or not) has at most: the blur of a typical
// drawn pixel.
struct BlurRegime {
  std::uint64_t triangles = 0;
  Quantiles motion_px, coc_px, area_px2;
  double motion_px_area_median = 0.0, coc_px_area_median = 0.0;
};

struct FrameSummary {
  std::uint64_t draws = 0;
  std::uint64_t triangles = 0;
  std::uint64_t vertices = 0;
  MotionBounds motion;
  CocBounds coc;
};

// MODEL.md §1: x_px = (x/w·0.5 + 0.5)·W, y_px = (0.5 − y/w·0.5)·H. Needs w ≠ 0.
glm::dvec2 screen_position_px(const glm::vec4& clip, std::uint32_t width, std::uint32_t height);

// MODEL.md §1: φ(w) = (W/2)·P00·a·(1/F − 1/w), signed, negative in front of the focal plane.
double coc_radius_px(double w, const Camera& camera, std::uint32_t width);

FrameSummary summarize(const Frame& frame);

// The nearest-rank order statistics of `values` (non-empty, finite; all 0 for none): p10, p50 and
// p90 are the values at index ⌊q·(n − 1)⌋ of the sorted values, max the largest.
Quantiles quantiles_of(std::vector<double> values);
// The smallest value v such that the entries with values at most v hold half the total area:
// the areas summed in the order std::sort puts the values in.
double area_median(const std::vector<double>& values, const std::vector<double>& areas);

// The frame's blur regime at width × height pixels (a trace is stretched to the size it is
// rendered at, MODEL.md §1).
BlurRegime blur_regime(const Frame& frame, std::uint32_t width, std::uint32_t height);

}  // namespace blursim::traces
