// Random triangles and samples for the coverage tests: clip positions with vertices behind the
// camera, triangles crossing w = 0 during the shutter, random lens shears, and samples aimed at
// the triangle (so that a good share is covered or close to an edge) or spread over the screen.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "coverage_reference.hpp"
#include "models/geometry/triangle5d.hpp"

namespace blursim::test {

class GeometryRng {
 public:
  explicit GeometryRng(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0, 1) < p; }
  std::mt19937_64& engine() { return rng_; }

  // A clip position whose projection is roughly on screen, at depth w (which may be ≤ 0).
  glm::vec4 clip(double w) {
    const double s = std::fabs(w) < 0.05 ? 1.0 : std::fabs(w);
    return glm::vec4(static_cast<float>(uniform(-1.5, 1.5) * s),
                     static_cast<float>(uniform(-1.5, 1.5) * s),
                     static_cast<float>(uniform(0.0, 1.0) * w), static_cast<float>(w));
  }

  // A lens point on the unit disk.
  void disk(double& u, double& v) {
    do {
      u = uniform(-1, 1);
      v = uniform(-1, 1);
    } while (u * u + v * v > 1.0);
  }

  // A random triangle of one of several families.
  geometry::Triangle5D triangle() {
    const int family = integer(0, 5);
    std::array<glm::vec4, 3> a, b;
    for (std::size_t i = 0; i < 3; ++i) {
      double w0 = uniform(0.3, 6.0), w1 = w0;
      switch (family) {
        case 0:
          break;  // in front, static depth
        case 1:
          w1 = uniform(0.3, 6.0);
          break;  // in front, moving in depth
        case 2:
          w0 = uniform(-3.0, 6.0);
          w1 = uniform(-3.0, 6.0);
          break;  // some behind
        case 3:
          w0 = uniform(0.5, 4.0);
          w1 = uniform(-4.0, -0.2);
          break;  // crosses w = 0
        case 4:
          w0 = uniform(-1.0, 1.0);
          w1 = w0;
          break;  // around the camera plane
        default:
          w0 = uniform(0.2, 3.0);
          w1 = w0 * uniform(0.5, 2.0);
          break;
      }
      a[i] = clip(w0);
      b[i] = chance(0.25) ? a[i] : clip(w1);
      if (family == 0 && chance(0.5)) b[i] = a[i] + glm::vec4(0.3f, -0.2f, 0.0f, 0.0f);
    }
    const double P = uniform(0.5, 3.0), radius = chance(0.3) ? 0.0 : uniform(0.0, 0.5);
    const double focus = uniform(0.3, 6.0);
    const auto lens =
        geometry::make_lens_shear(static_cast<float>(P), static_cast<float>(P * uniform(0.8, 1.2)),
                                  static_cast<float>(radius), static_cast<float>(focus));
    geometry::EffectSwitches fx;
    fx.motion = chance(0.7);
    fx.defocus = chance(0.7);
    fx.force_general = chance(0.2);
    return geometry::make_triangle(a[0], a[1], a[2], b[0], b[1], b[2], lens, fx,
                                   static_cast<float>(uniform(0.0, 0.99)));
  }

  // A sample (float NDC, u, v, t): aimed at a random (possibly outside) point of the triangle
  // seen from its lens point and time, or uniform over the screen. `last_on_edge()` tells whether
  // it was aimed exactly at an edge (then float and double legitimately disagree often).
  bool last_on_edge() const { return on_edge_; }
  void sample(const geometry::Triangle5D& tri, float& x, float& y, float& u, float& v, float& t) {
    on_edge_ = false;
    double du = 0, dv = 0;
    disk(du, dv);
    u = static_cast<float>(du);
    v = static_cast<float>(dv);
    t = static_cast<float>(uniform(0.0, 1.0));
    if (t >= 1.0f) t = 0.99999994f;
    if (chance(0.25)) {
      x = static_cast<float>(uniform(-1.2, 1.2));
      y = static_cast<float>(uniform(-1.2, 1.2));
      return;
    }
    // A point with barycentrics near the triangle (edges and vertices included).
    double bb[3];
    const int mode = integer(0, 3);
    double s = 0;
    for (double& c : bb) {
      c = mode == 0 ? uniform(0.0, 1.0) : uniform(-0.05, 1.0);
      s += c;
    }
    if (mode == 3) {  // on an edge
      bb[integer(0, 2)] = 0.0;
      on_edge_ = true;
    }
    if (s == 0) s = 1;
    const double kx = tri.defocused ? tri.lens.kx : 0.0, ky = tri.defocused ? tri.lens.ky : 0.0;
    const double F = tri.lens.focus;
    const double uu = tri.defocused ? du : 0.0, vv = tri.defocused ? dv : 0.0;
    double X = 0, Y = 0, W = 0;
    for (int i = 0; i < 3; ++i) {
      const auto p = ref_vertex(tri, i, t);
      const double c = bb[i] / s;
      X += c * (p[0] + uu * kx * (p[3] - F));
      Y += c * (p[1] + vv * ky * (p[3] - F));
      W += c * p[3];
    }
    if (std::fabs(W) < 1e-9) W = 1e-9;
    x = static_cast<float>(std::clamp(X / W, -4.0, 4.0));
    y = static_cast<float>(std::clamp(Y / W, -4.0, 4.0));
  }

 private:
  std::mt19937_64 rng_;
  bool on_edge_ = false;
};

}  // namespace blursim::test
