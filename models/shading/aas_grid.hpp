// The AAS shading grid of a primitive (MODEL.md §4, §5): cells of d∥ × d⊥ px in the orthonormal
// frame (e∥, e⊥), counted from the origin o (the primitive's bounding-box corner in that frame),
// so quads are whole from the corner on.
//   cell = floor(((x₀·e∥ − o∥)/d∥, (x₀·e⊥ − o⊥)/d⊥)), e⊥ = (−e∥.y, e∥.x).
#pragma once

#include <memory>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/vec2.hpp>

#include "models/shading/aas_setup.hpp"
#include "models/shading/shading_grid.hpp"

namespace blursim::shading {

class AasGrid final : public ShadingGrid {
 public:
  explicit AasGrid(const AasSetupT<float>& s)
      : e_par_{s.e_par_x, s.e_par_y},
        e_perp_{-s.e_par_y, s.e_par_x},
        d_par_(s.d_par),
        d_perp_(s.d_perp),
        o_par_(s.origin_par),
        o_perp_(s.origin_perp) {}

  // Both evaluate their dot products at half scale: halving is exact, so ordinary positions
  // give the same bits as at full scale, while positions and origins near FLT_MAX (far-off
  // extrapolations, primitives 1e38 px away) cannot overflow to ±∞, or to ∞ − ∞ = NaN, on the
  // way: cells saturate in to_cell, centres at ±FLT_MAX.
  Cell cell_of(glm::vec2 x0) const override {
    const glm::vec2 h = 0.5f * x0;
    const float a = h.x * e_par_.x + h.y * e_par_.y - 0.5f * o_par_;
    const float b = h.x * e_perp_.x + h.y * e_perp_.y - 0.5f * o_perp_;
    return Cell{to_cell(a / (0.5f * d_par_)), to_cell(b / (0.5f * d_perp_))};
  }
  glm::vec2 cell_center(Cell c) const override {
    const float a = 0.5f * o_par_ + (static_cast<float>(c.x) + 0.5f) * (0.5f * d_par_);
    const float b = 0.5f * o_perp_ + (static_cast<float>(c.y) + 0.5f) * (0.5f * d_perp_);
    return {twice_saturated(a * e_par_.x + b * e_perp_.x),
            twice_saturated(a * e_par_.y + b * e_perp_.y)};
  }
  std::unique_ptr<ShadingGrid> clone() const override { return std::make_unique<AasGrid>(*this); }

  glm::vec2 e_par() const { return e_par_; }
  float d_par() const { return d_par_; }
  float d_perp() const { return d_perp_; }

 private:
  static float twice_saturated(float v) {
    constexpr float big = std::numeric_limits<float>::max();
    return std::clamp(v + v, -big, big);
  }
  // Clamped like the DS grid's: positions far outside (extrapolation) stay representable.
  static std::int32_t to_cell(float v) {
    const float f = std::floor(v);
    if (!(f > -1.0e9f)) return -1000000000;
    if (!(f < 1.0e9f)) return 1000000000;
    return static_cast<std::int32_t>(f);
  }
  glm::vec2 e_par_;
  glm::vec2 e_perp_;
  float d_par_, d_perp_;
  float o_par_, o_perp_;
};

}  // namespace blursim::shading
