// A triangle over the shutter and the lens (MODEL.md §1, §3): three clip-space vertices at t = 0
// and t = 1, the lens, and which effects it carries. Its coverage test is in models/raster.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec4.hpp>

#include "models/geometry/lens.hpp"

namespace blursim::geometry {

// Which parameters a triangle's position depends on; the rasterizer picks the cheapest exact
// test for it (MODEL.md §10).
enum class TestPath : std::uint8_t { static2d = 0, time_only = 1, lens_only = 2, full5d = 3 };
inline constexpr const char* test_path_name(TestPath p) {
  constexpr const char* names[] = {"2d", "time", "lens", "5d"};
  return names[static_cast<int>(p)];
}

struct Triangle5D {
  std::array<glm::vec4, 3> open;   // clip positions at t = 0
  std::array<glm::vec4, 3> close;  // clip positions at t = 1
  LensShear lens;
  bool moves = false;      // simulate time: vertices differ between open and close
  bool defocused = false;  // simulate the lens
  float t_fixed = 0.5f;    // the time used when `moves` is false

  TestPath path() const { return static_cast<TestPath>((moves ? 1 : 0) | (defocused ? 2 : 0)); }
  // Clip position of vertex i at time t, or at t_fixed when the triangle does not move.
  glm::vec4 vertex_at(int i, float t) const {
    return moves ? clip_at(open[static_cast<std::size_t>(i)], close[static_cast<std::size_t>(i)], t)
                 : clip_at(open[static_cast<std::size_t>(i)], close[static_cast<std::size_t>(i)],
                           t_fixed);
  }
};

// Effects requested for a frame after applying the config's auto|on|off (MODEL.md §10).
struct EffectSwitches {
  bool motion = false;         // time is simulated for this frame (samples draw t)
  bool defocus = false;        // the lens is simulated (samples draw u, v)
  bool force_general = false;  // "on": every triangle takes the general path of its effects
};

// Builds the triangle and decides its path: it moves iff time is simulated and some vertex's
// open and close positions differ (or time is forced); it is defocused iff the lens is simulated.
Triangle5D make_triangle(const glm::vec4& a0, const glm::vec4& b0, const glm::vec4& c0,
                         const glm::vec4& a1, const glm::vec4& b1, const glm::vec4& c1,
                         const LensShear& lens, const EffectSwitches& effects, float t_ref);

}  // namespace blursim::geometry
