// The shading space of a primitive (MODEL.md §4): its screen projection at the reference lens
// point (0, 0) and reference time t_ref. A covered sample maps to x₀ = the projection of the same
// surface point (its barycentrics at its own u, v, t applied to the reference vertices), and the
// lanes of a shading quad get their attributes here, perspective-correctly.
#pragma once

#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "models/geometry/triangle5d.hpp"

namespace blursim::shading {

class ReferenceTriangle {
 public:
  ReferenceTriangle(const geometry::Triangle5D& tri, float t_ref, float near,
                    geometry::Viewport viewport);

  // False when a vertex is at or behind the near plane at t_ref: the projection is unusable and
  // samples fall back to their own screen position (counted as shading.ref_fallbacks).
  bool valid() const { return valid_; }

  // x₀ in pixels of the surface point with barycentrics b (valid() only).
  glm::vec2 shading_position(const std::array<float, 3>& b) const;

  // Perspective-correct barycentrics of the reference triangle at pixel position `x`; outside
  // the triangle they extrapolate (some negative). `inside` tells which. Degenerate cases give
  // the centroid.
  std::array<float, 3> barycentrics_at(glm::vec2 x, bool& inside) const;

  // The reference triangle's screen positions of its vertices (valid() only).
  const std::array<glm::vec2, 3>& screen_vertices() const { return screen_; }
  // barycentrics_at's homogeneous edge functions: e_i(x) = (ndc_x, ndc_y, 1)·n_i, b_i = e_i / Σe.
  const std::array<glm::vec3, 3>& edge_normals() const { return n_; }
  geometry::Viewport viewport() const { return viewport_; }

 private:
  std::array<glm::vec3, 3> q_{};  // (x, y, w) at t_ref, lens centre
  std::array<glm::vec3, 3> n_{};  // edge normals, sign-normalised
  std::array<glm::vec2, 3> screen_{};
  geometry::Viewport viewport_;
  bool valid_ = false;
};

// Inline: the shading of every sample and lane calls them.
inline glm::vec2 ReferenceTriangle::shading_position(const std::array<float, 3>& b) const {
  const glm::vec3 p = b[0] * q_[0] + b[1] * q_[1] + b[2] * q_[2];
  return {geometry::ndc_to_px_x(p.x / p.z, viewport_.width),
          geometry::ndc_to_px_y(p.y / p.z, viewport_.height)};
}

inline std::array<float, 3> ReferenceTriangle::barycentrics_at(glm::vec2 x, bool& inside) const {
  const glm::vec3 s{geometry::px_to_ndc_x(x.x, viewport_.width),
                    geometry::px_to_ndc_y(x.y, viewport_.height), 1.0f};
  const std::array<float, 3> e = {glm::dot(s, n_[0]), glm::dot(s, n_[1]), glm::dot(s, n_[2])};
  const float sum = e[0] + e[1] + e[2];
  inside = e[0] >= 0.0f && e[1] >= 0.0f && e[2] >= 0.0f;
  if (!(std::fabs(sum) > 0.0f) || !std::isfinite(sum)) {
    inside = false;
    return {1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f};
  }
  std::array<float, 3> b = {e[0] / sum, e[1] / sum, e[2] / sum};
  // Far outside, extrapolated weights can overflow: keep helper lanes finite.
  for (float& v : b)
    if (!std::isfinite(v)) return {1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f};
  return b;
}

}  // namespace blursim::shading
