#include "models/shading/reference_triangle.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace blursim::shading {

ReferenceTriangle::ReferenceTriangle(const geometry::Triangle5D& tri, float t_ref, float near,
                                     geometry::Viewport viewport)
    : viewport_(viewport) {
  valid_ = true;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4 p = tri.moves ? geometry::clip_at(tri.open[static_cast<std::size_t>(i)],
                                                      tri.close[static_cast<std::size_t>(i)], t_ref)
                                  : tri.vertex_at(i, t_ref);
    const auto k = static_cast<std::size_t>(i);
    q_[k] = {p.x, p.y, p.w};
    if (!(p.w > near)) valid_ = false;
    screen_[k] = {geometry::ndc_to_px_x(p.x / p.w, viewport.width),
                  geometry::ndc_to_px_y(p.y / p.w, viewport.height)};
  }
  n_ = {glm::cross(q_[1], q_[2]), glm::cross(q_[2], q_[0]), glm::cross(q_[0], q_[1])};
  const float d = glm::dot(q_[0], n_[0]);
  if (d < 0.0f)
    for (auto& n : n_) n = -n;
  for (const auto& s : screen_)
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) valid_ = false;
}

glm::vec2 ReferenceTriangle::shading_position(const std::array<float, 3>& b) const {
  const glm::vec3 p = b[0] * q_[0] + b[1] * q_[1] + b[2] * q_[2];
  return {geometry::ndc_to_px_x(p.x / p.z, viewport_.width),
          geometry::ndc_to_px_y(p.y / p.z, viewport_.height)};
}

std::array<float, 3> ReferenceTriangle::barycentrics_at(glm::vec2 x, bool& inside) const {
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
