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

}  // namespace blursim::traces
