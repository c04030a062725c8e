#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "models/shaders/pattern.hpp"

namespace blursim {
namespace {

// The reference: the mean of n×n midpoint samples of the unfiltered pattern over the rectangle.
double brute_force_box(glm::vec2 uv, glm::vec2 footprint, float f, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = uv.x + ((i + 0.5) / n - 0.5) * footprint.x;
    const double su = std::sin(2.0 * std::numbers::pi * f * u);
    for (int j = 0; j < n; ++j) {
      const double v = uv.y + ((j + 0.5) / n - 0.5) * footprint.y;
      sum += 0.5 + 0.5 * su * std::sin(2.0 * std::numbers::pi * f * v);
    }
  }
  return sum / (static_cast<double>(n) * n);
}

// The same with the float pattern_value, to tie the reference to the exposed function.
double brute_force_box_of_pattern_value(glm::vec2 uv, glm::vec2 footprint, float f, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::vec2 p(uv.x + static_cast<float>((i + 0.5) / n - 0.5) * footprint.x,
                        uv.y + static_cast<float>((j + 0.5) / n - 0.5) * footprint.y);
      sum += shaders::pattern_value(p, f);
    }
  }
  return sum / (static_cast<double>(n) * n);
}

TEST(Pattern, UnfilteredValues) {
  const float f = 4.0f;
  EXPECT_NEAR(shaders::pattern_value({0.25f / f, 0.25f / f}, f), 1.0f, 1e-6f);
  EXPECT_NEAR(shaders::pattern_value({0.25f / f, 0.75f / f}, f), 0.0f, 1e-6f);
  EXPECT_NEAR(shaders::pattern_value({0.0f, 0.3f}, f), 0.5f, 1e-6f);
  EXPECT_NEAR(shaders::pattern_value({1.25f / f, 2.25f / f}, f), 1.0f, 1e-6f);  // periodic
  EXPECT_EQ(shaders::pattern_value({0.3f, 0.7f}, 0.0f), 0.5f);                  // f = 0: flat
}

TEST(Pattern, FootprintIsTheBoundingBoxOfTheDerivatives) {
  const glm::vec2 fp = shaders::pattern_footprint({0.1f, -0.2f}, {-0.3f, 0.05f});
  EXPECT_NEAR(fp.x, 0.4f, 1e-7f);
  EXPECT_NEAR(fp.y, 0.25f, 1e-7f);
  EXPECT_EQ(shaders::pattern_footprint({0, 0}, {0, 0}), glm::vec2(0.0f));
}

TEST(Pattern, BoxFilteredMatchesNumericalIntegration) {
  const float frequencies[] = {1.0f, 3.7f, 16.0f};
  const glm::vec2 footprints_in_periods[] = {{0.01f, 0.02f}, {0.1f, 0.05f}, {0.5f, 0.5f},
                                             {0.3f, 1.7f},   {1.0f, 0.25f}, {2.6f, 3.3f}};
  const glm::vec2 uvs[] = {{0.1f, 0.2f}, {0.37f, 0.81f}, {2.03f, -1.4f}};
  for (const float f : frequencies) {
    for (const glm::vec2 fp_periods : footprints_in_periods) {
      const glm::vec2 fp = fp_periods / f;
      for (const glm::vec2 uv : uvs) {
        const double ref = brute_force_box(uv, fp, f, 400);
        EXPECT_NEAR(shaders::pattern_box_filtered(uv, fp, f), ref, 2e-5)
            << "f " << f << " footprint " << fp.x << "," << fp.y << " uv " << uv.x << "," << uv.y;
      }
    }
  }
  // Against the exposed unfiltered function itself (float evaluation: looser).
  for (const glm::vec2 fp_periods : footprints_in_periods) {
    const glm::vec2 uv(0.37f, 0.81f);
    const float f = 3.7f;
    EXPECT_NEAR(shaders::pattern_box_filtered(uv, fp_periods / f, f),
                brute_force_box_of_pattern_value(uv, fp_periods / f, f, 300), 1e-4);
  }
}

TEST(Pattern, TendsToTheUnfilteredValueAsTheFootprintShrinks) {
  const float f = 5.0f;
  for (const glm::vec2 uv :
       {glm::vec2(0.13f, 0.77f), glm::vec2(0.05f, 0.05f), glm::vec2(-3.3f, 9.1f)}) {
    EXPECT_EQ(shaders::pattern_box_filtered(uv, {0.0f, 0.0f}, f), shaders::pattern_value(uv, f));
    float previous_error = 1.0f;
    for (const float fp : {1e-1f, 1e-2f, 1e-3f, 1e-5f}) {
      const float error =
          std::fabs(shaders::pattern_box_filtered(uv, {fp, fp}, f) - shaders::pattern_value(uv, f));
      EXPECT_LE(error, previous_error);
      previous_error = error;
    }
    EXPECT_LT(previous_error, 1e-6f);
  }
}

TEST(Pattern, TendsToTheMeanAsTheFootprintCoversManyPeriods) {
  const float f = 8.0f;
  const glm::vec2 uv(0.25f / f, 0.25f / f);  // a peak: unfiltered 1
  EXPECT_NEAR(shaders::pattern_box_filtered(uv, {0.0f, 0.0f}, f), 1.0f, 1e-6f);
  // |p̄ − 0.5| <= 0.5 / (π f Δ)² for Δ = Δu = Δv.
  for (const float periods : {10.0f, 100.0f, 1000.0f}) {
    const float d = periods / f;
    const double bound = 0.5 / std::pow(std::numbers::pi * periods, 2.0);
    EXPECT_LE(std::fabs(shaders::pattern_box_filtered(uv, {d, d}, f) - 0.5), bound + 1e-7);
  }
  // A whole number of periods on one axis cancels exactly.
  EXPECT_NEAR(shaders::pattern_box_filtered(uv, {3.0f / f, 0.01f}, f), 0.5f, 1e-6f);
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(shaders::pattern_box_filtered(uv, {inf, inf}, f), 0.5f);
  EXPECT_EQ(shaders::pattern_box_filtered(uv, {1e30f, 1e30f}, f), 0.5f);
}

TEST(Pattern, NoNanForDegenerateInput) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const glm::vec2 uv :
       {glm::vec2(0.1f, 0.2f), glm::vec2(1e30f, -1e30f), glm::vec2(inf, nan)}) {
    for (const glm::vec2 fp :
         {glm::vec2(0.0f), glm::vec2(-0.1f, 0.2f), glm::vec2(inf), glm::vec2(nan)}) {
      for (const float f : {0.0f, 1.0f, 1e30f, inf, nan}) {
        const float p = shaders::pattern_box_filtered(uv, fp, f);
        EXPECT_TRUE(std::isfinite(p));
        EXPECT_GE(p, 0.0f);
        EXPECT_LE(p, 1.0f);
        EXPECT_TRUE(std::isfinite(shaders::pattern_value(uv, f)));
      }
    }
  }
}

TEST(Pattern, Sinc) {
  EXPECT_EQ(shaders::sinc(0.0), 1.0);
  EXPECT_NEAR(shaders::sinc(std::numbers::pi), 0.0, 1e-15);
  EXPECT_NEAR(shaders::sinc(1e-5), std::sin(1e-5) / 1e-5, 1e-15);
  EXPECT_NEAR(shaders::sinc(0.5), std::sin(0.5) / 0.5, 1e-15);
}

}  // namespace
}  // namespace blursim
