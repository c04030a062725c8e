#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "models/common/errors.hpp"
#include "models/resolve/pixel_filter.hpp"

namespace blursim {
namespace {

std::vector<std::unique_ptr<const resolve::PixelFilter>> all_filters() {
  std::vector<std::unique_ptr<const resolve::PixelFilter>> filters;
  for (const std::string& kind : resolve::PixelFilterRegistry::names()) {
    for (const float radius : {0.5f, 1.0f, 1.5f, 2.0f, 3.7f}) {
      filters.push_back(resolve::make_pixel_filter({kind, radius}));
    }
  }
  return filters;
}

TEST(PixelFilter, UnitAtTheCentreAndZeroAtAndBeyondTheRadius) {
  for (const auto& f : all_filters()) {
    const float r = f->radius();
    SCOPED_TRACE(std::string(f->name()) + " r=" + std::to_string(r));
    EXPECT_NEAR(f->weight_1d(0.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(f->weight(0.0f, 0.0f), 1.0f, 1e-6f);
    EXPECT_EQ(f->weight_1d(-r), 0.0f);
    EXPECT_EQ(f->weight_1d(r * 1.01f), 0.0f);
    EXPECT_EQ(f->weight_1d(-r * 1.01f), 0.0f);
    EXPECT_EQ(f->weight_1d(100.0f), 0.0f);
    EXPECT_EQ(f->weight_1d(std::numeric_limits<float>::quiet_NaN()), 0.0f);
    // At +radius: 0, except the half-open box (1 on (−r, r]), documented.
    EXPECT_EQ(f->weight_1d(r), f->name() == "box" ? 1.0f : 0.0f);
  }
}

TEST(PixelFilter, SymmetricNonNegativeNonIncreasingAndSeparable) {
  for (const auto& f : all_filters()) {
    const float r = f->radius();
    SCOPED_TRACE(std::string(f->name()) + " r=" + std::to_string(r));
    float previous = f->weight_1d(0.0f);
    for (int k = 1; k < 200; ++k) {
      const float d = r * static_cast<float>(k) / 200.0f;
      const float w = f->weight_1d(d);
      EXPECT_EQ(w, f->weight_1d(-d)) << d;
      EXPECT_GE(w, 0.0f);
      EXPECT_LE(w, previous + 1e-7f) << d;
      previous = w;
      EXPECT_EQ(f->weight(d, 0.3f * r), w * f->weight_1d(0.3f * r));
      EXPECT_EQ(f->weight(d, -0.3f * r), f->weight(-d, 0.3f * r));
    }
  }
}

TEST(PixelFilter, ShapesAtKnownPoints) {
  EXPECT_NEAR(resolve::TentFilter(2.0f).weight_1d(0.5f), 0.75f, 1e-7f);
  EXPECT_NEAR(resolve::TentFilter(1.0f).weight_1d(-0.8f), 0.2f, 1e-6f);
  const resolve::GaussianFilter g(1.5f);
  EXPECT_FLOAT_EQ(g.sigma(), 0.5f);
  const double edge = std::exp(-4.5);
  EXPECT_NEAR(g.weight_1d(0.5f), (std::exp(-0.5) - edge) / (1.0 - edge), 1e-6);
  // Blackman–Harris: at half the radius cos(π/2) = 0, cos(π) = −1, cos(3π/2) = 0: a0 − a2.
  EXPECT_NEAR(resolve::BlackmanHarrisFilter(2.0f).weight_1d(1.0f), 0.35875 - 0.14128, 1e-6);
  EXPECT_EQ(resolve::BoxFilter(0.5f).weight_1d(0.49f), 1.0f);
}

TEST(PixelFilter, NamesAndSpecs) {
  for (const std::string& kind : resolve::PixelFilterRegistry::names()) {
    EXPECT_EQ(resolve::make_pixel_filter({kind, 1.25f})->name(), kind);
    EXPECT_EQ(resolve::make_pixel_filter({kind, 1.25f})->radius(), 1.25f);
  }
  EXPECT_EQ(resolve::PixelFilterRegistry::names(),
            (std::vector<std::string>{"box", "tent", "gaussian", "blackman_harris"}));
  EXPECT_EQ(resolve::PixelFilterRegistry::find("mitchell"), nullptr);
  EXPECT_THROW(resolve::make_pixel_filter({"mitchell", 1.0f}), InternalError);
  EXPECT_EQ(resolve::PixelFilterSpec{}.name, "box");
  EXPECT_EQ(resolve::PixelFilterSpec{}.radius, 0.5f);
}

TEST(PixelFilter, BadRadiusIsRejected) {
  for (const float r : {0.0f, -1.0f, 65.0f, std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity()}) {
    EXPECT_THROW(resolve::make_pixel_filter({"tent", r}), InternalError) << r;
  }
}

}  // namespace
}  // namespace blursim
