// A one-triangle frame whose blur bounds are worked out by hand (MODEL.md §1), with
// W = 100, H = 50, P00 = P11 = 2, a = 0.5, F = 4, near = 0.1:
//   v0 moves from clip (0,0,0,2) to (1,0.5,0,2): screen (50,25) -> (75,18.75), |Δ| = √664.0625;
//      φ(2) = 50·2·0.5·(1/4 − 1/2) = −12.5 px at both times.
//   v1 stays at (0,0,0,4), on the focal plane: no motion, φ = 0.
//   v2 goes from behind the camera (w = −1) to w = 8: no motion counted; φ(8) = +6.25 px at t = 1.
#pragma once

#include <cmath>

#include "traces/format/trace.hpp"

namespace blursim::traces::test {

inline const double kKnownMaxMotion = std::sqrt(664.0625);

inline Trace make_known_trace() {
  Frame frame;
  frame.width = 100;
  frame.height = 50;
  frame.spp = 8;
  frame.camera = {2.0f, 2.0f, 0.1f, 0.5f, 4.0f};
  frame.effects = {true, true};
  frame.materials.resize(1);
  Draw draw;
  draw.name = "tri";
  Vertex v0, v1, v2;
  v0.clip_open = {0, 0, 0, 2};
  v0.clip_close = {1, 0.5f, 0, 2};
  v1.clip_open = v1.clip_close = {0, 0, 0, 4};
  v2.clip_open = {0, 0, 0, -1};
  v2.clip_close = {0, 0, 0, 8};
  draw.vertices = {v0, v1, v2};
  draw.indices = {0, 1, 2};
  frame.draws.push_back(draw);
  Trace trace;
  trace.source = "known";
  trace.frames.push_back(frame);
  return trace;
}

}  // namespace blursim::traces::test
