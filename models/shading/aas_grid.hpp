// The AAS shading grid of a primitive (MODEL.md §4, §5): cells of d∥ × d⊥ px in the orthonormal
// frame (e∥, e⊥), counted from the origin o (the primitive's bounding-box corner in that frame),
// so quads are whole from the corner on.
//   cell = floor(((x₀·e∥ − o∥)/d∥, (x₀·e⊥ − o⊥)/d⊥)), e⊥ = (−e∥.y, e∥.x).
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

#include "models/shading/aas_setup.hpp"
#include "models/shading/shading_grid.hpp"

namespace blursim::models {

class AasGrid final : public ShadingGrid {
 public:
  explicit AasGrid(const AasSetupT<float>& s)
      : e_par_{s.e_par_x, s.e_par_y},
        e_perp_{-s.e_par_y, s.e_par_x},
        d_par_(s.d_par),
        d_perp_(s.d_perp),
        o_par_(s.origin_par),
        o_perp_(s.origin_perp) {}

  Cell cell_of(glm::vec2 x0) const override {
    const float a = x0.x * e_par_.x + x0.y * e_par_.y - o_par_;
    const float b = x0.x * e_perp_.x + x0.y * e_perp_.y - o_perp_;
    return Cell{to_cell(a / d_par_), to_cell(b / d_perp_)};
  }
  glm::vec2 cell_center(Cell c) const override {
    const float a = o_par_ + (static_cast<float>(c.x) + 0.5f) * d_par_;
    const float b = o_perp_ + (static_cast<float>(c.y) + 0.5f) * d_perp_;
    return {a * e_par_.x + b * e_perp_.x, a * e_par_.y + b * e_perp_.y};
  }

  glm::vec2 e_par() const { return e_par_; }
  float d_par() const { return d_par_; }
  float d_perp() const { return d_perp_; }

 private:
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

}  // namespace blursim::models
