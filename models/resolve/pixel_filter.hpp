// Pixel reconstruction filters R (MODEL.md §7): each sample adds its colour to every pixel
// whose centre lies within the filter's radius, with weight R(centre − sample). Every filter is
// separable, R(dx, dy) = r(dx)·r(dy), with r(0) = 1 and r(x) = 0 for |x| >= radius, except that
// the box is half-open, 1 on (−radius, radius], so that the 1-px box (radius 0.5) assigns each
// sample to exactly the pixel floor(x), floor(y) it lies in.
//
//   box             r(x) = 1
//   tent            r(x) = 1 − |x|/radius
//   gaussian        r(x) = (exp(−x²/2σ²) − exp(−radius²/2σ²)) / (1 − exp(−radius²/2σ²)),
//                   σ = radius/3: the Gaussian shifted to reach 0 at the radius, rescaled to
//                   r(0) = 1 (the shift takes away e^−4.5 ≈ 1.1% of the peak)
//   blackman_harris r(x) = a0 + a1·cos(πx/R) + a2·cos(2πx/R) + a3·cos(3πx/R), R = radius, the
//                   4-term Blackman–Harris window (Harris 1978, a = 0.35875, 0.48829, 0.14128,
//                   0.01168) centred on 0 with its ends at ±radius; truncated to 0 at |x| >= R,
//                   where the window itself is a0 − a1 + a2 − a3 = 6e-5
//
// One interface, one small class per filter, each registered under its config name
// (resolve.filter) in PixelFilterRegistry; weight() is the separable product of weight_1d().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "models/common/registry.hpp"

namespace blursim::resolve {

class PixelFilter;

// Makes a filter of the given radius (px).
using PixelFilterFactory = std::unique_ptr<const PixelFilter> (*)(float radius);
using PixelFilterRegistry = Registry<PixelFilterFactory>;

struct PixelFilterSpec {
  static constexpr float max_radius = 64.0f;  // px

  std::string name = "box";  // a PixelFilterRegistry name; MODEL.md §7 [choice: default]
  float radius = 0.5f;       // px, in (0, max_radius]
};

class PixelFilter {
 public:
  virtual ~PixelFilter() = default;

  virtual std::string_view name() const = 0;   // its registered name
  virtual float weight_1d(float d) const = 0;  // d in px, centre − sample

  float weight(float dx, float dy) const { return weight_1d(dx) * weight_1d(dy); }
  float radius() const { return radius_; }

 protected:
  // Throws InternalError unless 0 < radius <= PixelFilterSpec::max_radius.
  explicit PixelFilter(float radius);

 private:
  float radius_;
};

class BoxFilter final : public PixelFilter {
 public:
  explicit BoxFilter(float radius = 0.5f) : PixelFilter(radius) {}
  std::string_view name() const override { return "box"; }
  float weight_1d(float d) const override;
};

class TentFilter final : public PixelFilter {
 public:
  explicit TentFilter(float radius = 1.0f) : PixelFilter(radius) {}
  std::string_view name() const override { return "tent"; }
  float weight_1d(float d) const override;
};

class GaussianFilter final : public PixelFilter {
 public:
  explicit GaussianFilter(float radius = 1.5f);
  std::string_view name() const override { return "gaussian"; }
  float weight_1d(float d) const override;
  float sigma() const { return sigma_; }

 private:
  float sigma_;
  double edge_;  // exp(−radius²/2σ²)
};

class BlackmanHarrisFilter final : public PixelFilter {
 public:
  explicit BlackmanHarrisFilter(float radius = 2.0f) : PixelFilter(radius) {}
  std::string_view name() const override { return "blackman_harris"; }
  float weight_1d(float d) const override;
};

// Throws InternalError for a radius out of range.
std::unique_ptr<const PixelFilter> make_pixel_filter(const PixelFilterSpec& spec);

}  // namespace blursim::resolve
