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

}  // namespace blursim::shading
