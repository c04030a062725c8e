#include "models/shaders/pattern.hpp"

#include <cmath>
#include <numbers>

namespace blursim::shaders {
namespace {

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

// sin(2π·f·c) with the phase f·c reduced to [0, 1) in double.
double sine_cycles(double c, double f) {
  const double phase = f * c;
  if (!std::isfinite(phase)) return 0.0;
  return std::sin(2.0 * std::numbers::pi * (phase - std::floor(phase)));
}

// The box average of sin(2πfs) over [c ± Δ/2], as a factor of sin(2πfc).
double box_factor(double extent, double f) {
  const double x = std::numbers::pi * f * std::fabs(extent);
  if (std::isnan(x)) return 1.0;  // NaN extent: treated as zero
  if (std::isinf(x)) return 0.0;  // infinite footprint: the mean
  return sinc(x);
}

}  // namespace

double sinc(double x) {
  if (std::fabs(x) < 1.0e-4) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}

float pattern_value(glm::vec2 uv, float frequency) {
  const double f = finite_or_zero(frequency);
  const double su = sine_cycles(finite_or_zero(uv.x), f);
  const double sv = sine_cycles(finite_or_zero(uv.y), f);
  return static_cast<float>(0.5 + 0.5 * su * sv);
}

glm::vec2 pattern_footprint(glm::vec2 duv_dx, glm::vec2 duv_dy) {
  return {std::fabs(duv_dx.x) + std::fabs(duv_dy.x), std::fabs(duv_dx.y) + std::fabs(duv_dy.y)};
}

float pattern_box_filtered(glm::vec2 uv, glm::vec2 footprint, float frequency) {
  const double f = finite_or_zero(frequency);
  const double su = sine_cycles(finite_or_zero(uv.x), f) * box_factor(footprint.x, f);
  const double sv = sine_cycles(finite_or_zero(uv.y), f) * box_factor(footprint.y, f);
  return static_cast<float>(0.5 + 0.5 * su * sv);
}

}  // namespace blursim::shaders
