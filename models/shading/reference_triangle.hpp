// The shading space of a primitive (MODEL.md §4): its screen projection at the reference lens
// point (0, 0) and reference time t_ref. A covered sample maps to x₀ = the projection of the same
// surface point (its barycentrics at its own u, v, t applied to the reference vertices), and the
// lanes of a shading quad get their attributes here, perspective-correctly.
#pragma once

#include <array>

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

}  // namespace blursim::shading
