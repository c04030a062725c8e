// The thin lens and the screen mapping of MODEL.md §1, in the units the rasterizer uses.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace blursim::geometry {

// Clip-space lens shear: x' = x + u·kx·(w − F), y' = y + v·ky·(w − F), with kx = P00·a/F and
// ky = P11·a/F. Points on the focal plane (w = F) do not move.
struct LensShear {
  float kx = 0.0f;
  float ky = 0.0f;
  float focus = 1.0f;  // F, w units
  bool active() const { return kx != 0.0f || ky != 0.0f; }
};

inline LensShear make_lens_shear(float proj_x, float proj_y, float lens_radius, float focus) {
  if (!(lens_radius > 0.0f) || !(focus > 0.0f))
    return LensShear{0.0f, 0.0f, focus > 0 ? focus : 1.0f};
  return LensShear{proj_x * lens_radius / focus, proj_y * lens_radius / focus, focus};
}

struct Viewport {
  float width = 0.0f;
  float height = 0.0f;
};

// Signed circle-of-confusion radius in pixels, φ(w) = (W/2)·P00·a·(1/F − 1/w) (MODEL.md §1):
// negative in front of the focal plane.
inline double coc_radius_px(double w, double width_px, double proj_x, double lens_radius,
                            double focus) {
  return 0.5 * width_px * proj_x * lens_radius * (1.0 / focus - 1.0 / w);
}

// Clip position at time t (linear in clip space over the shutter).
inline glm::vec4 clip_at(const glm::vec4& p0, const glm::vec4& p1, float t) {
  return p0 + t * (p1 - p0);
}

// The (x', y', w) of a clip position seen from lens point (u, v).
inline glm::vec3 sheared_xyw(const glm::vec4& p, float u, float v, const LensShear& lens) {
  const float d = p.w - lens.focus;
  return {p.x + u * lens.kx * d, p.y + v * lens.ky * d, p.w};
}

// Pixel coordinates of NDC and back (y down in pixels, up in NDC).
inline float ndc_to_px_x(float x_ndc, float width) {
  return (x_ndc * 0.5f + 0.5f) * width;
}
inline float ndc_to_px_y(float y_ndc, float height) {
  return (0.5f - y_ndc * 0.5f) * height;
}
inline float px_to_ndc_x(float x_px, float width) {
  return x_px / width * 2.0f - 1.0f;
}
inline float px_to_ndc_y(float y_px, float height) {
  return 1.0f - y_px / height * 2.0f;
}

}  // namespace blursim::geometry
