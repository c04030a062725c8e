#include "models/resolve/pixel_filter.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "models/common/errors.hpp"

namespace blursim::resolve {
namespace {

template <class Filter>
std::unique_ptr<const PixelFilter> make(float radius) {
  return std::make_unique<Filter>(radius);
}

}  // namespace

PixelFilter::PixelFilter(float radius) : radius_(radius) {
  if (!(radius > 0.0f && radius <= PixelFilterSpec::max_radius)) {
    throw InternalError("pixel filter radius " + std::to_string(radius) +
                        " px is out of range; use a radius in (0, " +
                        std::to_string(PixelFilterSpec::max_radius) + "]");
  }
}

BLURSIM_REGISTER(PixelFilterRegistry, "box", 0, &make<BoxFilter>);
float BoxFilter::weight_1d(float d) const {
  return (d > -radius() && d <= radius()) ? 1.0f : 0.0f;
}

BLURSIM_REGISTER(PixelFilterRegistry, "tent", 1, &make<TentFilter>);
float TentFilter::weight_1d(float d) const {
  const float a = std::fabs(d);
  return a < radius() ? 1.0f - a / radius() : 0.0f;
}

BLURSIM_REGISTER(PixelFilterRegistry, "gaussian", 2, &make<GaussianFilter>);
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

BLURSIM_REGISTER(PixelFilterRegistry, "blackman_harris", 3, &make<BlackmanHarrisFilter>);
float BlackmanHarrisFilter::weight_1d(float d) const {
  const double a = std::fabs(static_cast<double>(d));
  if (!(a < radius())) return 0.0f;
  const double x = std::numbers::pi * a / radius();
  const double w =
      0.35875 + 0.48829 * std::cos(x) + 0.14128 * std::cos(2.0 * x) + 0.01168 * std::cos(3.0 * x);
  return static_cast<float>(w);
}

std::unique_ptr<const PixelFilter> make_pixel_filter(const PixelFilterSpec& spec) {
  const auto* entry = PixelFilterRegistry::find(spec.name);
  if (!entry) {
    std::string known;
    for (const auto& n : PixelFilterRegistry::names()) known += (known.empty() ? "" : ", ") + n;
    throw InternalError("unknown pixel filter '" + spec.name + "': use one of " + known);
  }
  return entry->factory(spec.radius);
}

}  // namespace blursim::resolve
