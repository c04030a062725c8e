#include "models/raster/bounds.hpp"

#include <algorithm>
#include <cmath>

namespace blursim::models {
namespace {

// Float rounding of the projection: widen every box by this much (pixels, relative).
float margin(float v) { return 1e-3f + 1e-5f * std::fabs(v); }

}  // namespace

TriangleBounds::TriangleBounds(const Triangle5D& tri, float near, Viewport viewport)
    : tri_(tri), viewport_(viewport) {
  const int vw = static_cast<int>(viewport.width), vh = static_cast<int>(viewport.height);
  finite_ = true;
  for (int i = 0; i < 3; ++i) {
    const float wa = tri.vertex_at(i, 0.0f).w, wb = tri.vertex_at(i, 1.0f).w;
    if (!(wa > near) || !(wb > near)) finite_ = false;
  }
  if (!finite_) {
    pixels_ = {0, 0, vw, vh};
    return;
  }
  const ScreenBox all = box(0.0f, 1.0f, -1.0f, 1.0f, -1.0f, 1.0f);
  if (!std::isfinite(all.x0) || !std::isfinite(all.x1) || !std::isfinite(all.y0) ||
      !std::isfinite(all.y1)) {
    finite_ = false;
    pixels_ = {0, 0, vw, vh};
    return;
  }
  // Sample positions are pixel + [0, 1): pixel i can hold samples in [i, i + 1).
  const auto clampi = [](float v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi)));
  };
  pixels_ = {clampi(std::floor(all.x0), 0, vw), clampi(std::floor(all.y0), 0, vh),
             clampi(std::floor(all.x1) + 1.0f, 0, vw), clampi(std::floor(all.y1) + 1.0f, 0, vh)};
  for (int k = 0; k < kTimeBins; ++k)
    time_boxes_[static_cast<std::size_t>(k)] =
        box(static_cast<float>(k) / kTimeBins, static_cast<float>(k + 1) / kTimeBins, -1, 1, -1, 1);
  for (int k = 0; k < kLensBins; ++k) {
    const float a = -1.0f + 2.0f * static_cast<float>(k) / kLensBins;
    const float b = -1.0f + 2.0f * static_cast<float>(k + 1) / kLensBins;
    u_boxes_[static_cast<std::size_t>(k)] = box(0, 1, a, b, -1, 1);
    v_boxes_[static_cast<std::size_t>(k)] = box(0, 1, -1, 1, a, b);
  }
}

ScreenBox TriangleBounds::box(float t0, float t1, float u0, float u1, float v0, float v1) const {
  if (!tri_.moves) t0 = t1 = tri_.t_fixed;
  if (!tri_.defocused) u0 = u1 = v0 = v1 = 0.0f;
  ScreenBox b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < 3; ++i)
    for (float t : {t0, t1}) {
      const glm::vec4 p = tri_.vertex_at(i, t);
      const float d = p.w - tri_.lens.focus;
      for (float u : {u0, u1}) {
        const float x = ndc_to_px_x((p.x + u * tri_.lens.kx * d) / p.w, viewport_.width);
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
      }
      for (float v : {v0, v1}) {
        const float y = ndc_to_px_y((p.y + v * tri_.lens.ky * d) / p.w, viewport_.height);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
    }
  b.x0 -= margin(b.x0);
  b.y0 -= margin(b.y0);
  b.x1 += margin(b.x1);
  b.y1 += margin(b.y1);
  return b;
}

std::uint32_t TriangleBounds::time_mask(float px0, float py0, float px1, float py1) const {
  if (!finite_ || !tri_.moves) return (1u << kTimeBins) - 1;
  std::uint32_t m = 0;
  for (int k = 0; k < kTimeBins; ++k)
    if (time_boxes_[static_cast<std::size_t>(k)].overlaps(px0, py0, px1, py1)) m |= 1u << k;
  return m;
}

std::uint32_t TriangleBounds::lens_u_mask(float px0, float px1) const {
  if (!finite_ || !tri_.defocused) return (1u << kLensBins) - 1;
  std::uint32_t m = 0;
  for (int k = 0; k < kLensBins; ++k) {
    const auto& b = u_boxes_[static_cast<std::size_t>(k)];
    if (b.x0 <= px1 && px0 <= b.x1) m |= 1u << k;
  }
  return m;
}

std::uint32_t TriangleBounds::lens_v_mask(float py0, float py1) const {
  if (!finite_ || !tri_.defocused) return (1u << kLensBins) - 1;
  std::uint32_t m = 0;
  for (int k = 0; k < kLensBins; ++k) {
    const auto& b = v_boxes_[static_cast<std::size_t>(k)];
    if (b.y0 <= py1 && py0 <= b.y1) m |= 1u << k;
  }
  return m;
}

}  // namespace blursim::models
