#include "models/resolve/pixel_filter.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace blursim {
namespace {

constexpr std::array<std::pair<PixelFilterKind, std::string_view>, 4> filter_names{{
    {PixelFilterKind::box, "box"},
    {PixelFilterKind::tent, "tent"},
    {PixelFilterKind::gaussian, "gaussian"},
    {PixelFilterKind::blackman_harris, "blackman_harris"},
}};

}  // namespace

std::string_view pixel_filter_name(PixelFilterKind kind) {
  for (const auto& [k, name] : filter_names) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<PixelFilterKind> pixel_filter_from_name(std::string_view name) {
  for (const auto& [k, n] : filter_names) {
    if (n == name) return k;
  }
  return std::nullopt;
}

PixelFilter::PixelFilter(float radius) : radius_(radius) {
  if (!(radius > 0.0f && radius <= PixelFilterSpec::max_radius)) {
    throw std::invalid_argument("pixel filter radius " + std::to_string(radius) +
                                " px is out of range; use a radius in (0, " +
                                std::to_string(PixelFilterSpec::max_radius) + "]");
  }
}

float BoxFilter::weight_1d(float d) const {
  return (d > -radius() && d <= radius()) ? 1.0f : 0.0f;
}

float TentFilter::weight_1d(float d) const {
  const float a = std::fabs(d);
  return a < radius() ? 1.0f - a / radius() : 0.0f;
}

GaussianFilter::GaussianFilter(float radius)
    : PixelFilter(radius),
      sigma_(radius / 3.0f),
      edge_(std::exp(-static_cast<double>(radius) * radius /
                     (2.0 * static_cast<double>(sigma_) * sigma_))) {}

float GaussianFilter::weight_1d(float d) const {
  const double a = std::fabs(static_cast<double>(d));
  if (!(a < radius())) return 0.0f;
  const double s = sigma_;
  const double g = std::exp(-a * a / (2.0 * s * s));
  const double w = (g - edge_) / (1.0 - edge_);
  return w > 0.0 ? static_cast<float>(w) : 0.0f;
}

float BlackmanHarrisFilter::weight_1d(float d) const {
  const double a = std::fabs(static_cast<double>(d));
  if (!(a < radius())) return 0.0f;
  const double x = std::numbers::pi * a / radius();
  const double w =
      0.35875 + 0.48829 * std::cos(x) + 0.14128 * std::cos(2.0 * x) + 0.01168 * std::cos(3.0 * x);
  return static_cast<float>(w);
}

std::unique_ptr<const PixelFilter> make_pixel_filter(const PixelFilterSpec& spec) {
  switch (spec.kind) {
    case PixelFilterKind::box:
      return std::make_unique<BoxFilter>(spec.radius);
    case PixelFilterKind::tent:
      return std::make_unique<TentFilter>(spec.radius);
    case PixelFilterKind::gaussian:
      return std::make_unique<GaussianFilter>(spec.radius);
    case PixelFilterKind::blackman_harris:
      return std::make_unique<BlackmanHarrisFilter>(spec.radius);
  }
  throw std::invalid_argument("unknown pixel filter kind");
}

}  // namespace blursim
