// Builders for AAS setup tests: triangles given by their screen motion and depth, in a known
// camera, so expected spacings follow from MODEL.md §5 by hand.
#pragma once

#include <array>
#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "models/shading/aas_setup.hpp"

namespace blursim::shading::testing {

inline constexpr float kWidth = 1280.0f;
inline constexpr float kHeight = 720.0f;

inline shading::AasCamera test_camera(float coc_scale = 0.0f, float focus = 10.0f) {
  shading::AasCamera c;
  c.width = kWidth;
  c.height = kHeight;
  c.coc_scale = coc_scale;
  c.focus = focus;
  c.near = 0.1f;
  return c;
}

// The cases here were worked out for the nearest direction's bound; mean_params for the other.
inline shading::AasParams test_params(float f_s = 3.0f, float f_a = 2.0f, float d_max = 64.0f) {
  shading::AasParams p;
  p.direction = shading::AasDirection::nearest;
  p.f_shutter = f_s;
  p.f_aperture = f_a;
  p.max_spacing = d_max;
  return p;
}

// Clip position of screen point (sx, sy) px at depth w.
inline glm::vec4 clip_of(glm::vec2 s, float w) {
  const float xn = s.x / kWidth * 2.0f - 1.0f;
  const float yn = 1.0f - s.y / kHeight * 2.0f;
  return {xn * w, yn * w, 0.5f * w, w};
}

// A triangle with screen vertices `s` at shutter open, moved by `mu[i]` px at close, at depths
// w0 (open) and w1 (close) per vertex.
inline shading::AasPrimitive moving_triangle(std::array<glm::vec2, 3> s,
                                             std::array<glm::vec2, 3> mu, std::array<float, 3> w0,
                                             std::array<float, 3> w1, bool defocused = false) {
  shading::AasPrimitive p;
  for (std::size_t i = 0; i < 3; ++i) {
    p.open[i] = clip_of(s[i], w0[i]);
    p.close[i] = clip_of(s[i] + mu[i], w1[i]);
    p.reference_screen[i] = s[i] + 0.5f * mu[i];
  }
  p.moves = true;
  p.defocused = defocused;
  return p;
}

inline shading::AasPrimitive translating_triangle(glm::vec2 mu, float w = 5.0f,
                                                  bool defocused = false) {
  return moving_triangle({glm::vec2{600, 300}, glm::vec2{660, 310}, glm::vec2{620, 360}},
                         {mu, mu, mu}, {w, w, w}, {w, w, w}, defocused);
}

inline shading::AasPrimitive static_triangle(std::array<float, 3> w, bool defocused) {
  shading::AasPrimitive p =
      moving_triangle({glm::vec2{600, 300}, glm::vec2{660, 310}, glm::vec2{620, 360}},
                      {glm::vec2{0}, glm::vec2{0}, glm::vec2{0}}, w, w, defocused);
  p.moves = false;
  return p;
}

// The outcome of a setup, as the grids take it: direction e∥ at `angle`, spacings d∥ and d⊥.
inline shading::AasSetupT<float> setup(float angle, float d_par, float d_perp) {
  shading::AasSetupT<float> s;
  s.e_par_x = std::cos(angle);
  s.e_par_y = std::sin(angle);
  s.d_par = d_par;
  s.d_perp = d_perp;
  return s;
}

}  // namespace blursim::shading::testing
