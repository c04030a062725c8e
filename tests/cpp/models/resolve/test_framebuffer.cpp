#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "models/common/errors.hpp"
#include "models/resolve/framebuffer.hpp"

namespace blursim {
namespace {

struct Sample {
  float x, y;
  glm::vec4 rgba;
};

std::vector<Sample> random_samples(std::uint32_t w, std::uint32_t h, std::size_t n,
                                   std::uint32_t seed, float margin = 0.0f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> x(-margin, static_cast<float>(w) + margin);
  std::uniform_real_distribution<float> y(-margin, static_cast<float>(h) + margin);
  std::uniform_real_distribution<float> c(0.0f, 1.0f);
  std::vector<Sample> samples(n);
  for (Sample& s : samples) s = {x(rng), y(rng), {c(rng), c(rng), c(rng), c(rng)}};
  return samples;
}

const std::vector<resolve::PixelFilterSpec> specs = {
    {"box", 0.5f},      {"box", 1.0f},      {"tent", 1.0f},           {"tent", 2.0f},
    {"gaussian", 1.5f}, {"gaussian", 0.8f}, {"blackman_harris", 2.0f}};

TEST(Framebuffer, ResolveOfAConstantColourIsThatColour) {
  const glm::vec4 c(0.2f, 0.4f, 0.6f, 0.8f);
  for (const resolve::PixelFilterSpec& spec : specs) {
    resolve::Framebuffer fb(13, 7, spec, glm::vec4(0.0f));
    for (Sample s : random_samples(13, 7, 2000, 5, 2.0f)) fb.add_sample(s.x, s.y, c);
    for (std::uint32_t j = 0; j < 7; ++j) {
      for (std::uint32_t i = 0; i < 13; ++i) {
        ASSERT_GT(fb.weight_sum(i, j), 0.0);
        const glm::vec4 p = fb.resolved_pixel(i, j);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(p[k], c[k], 1e-6f);
      }
    }
  }
}

// The 1-px box is the plain mean of the samples inside each pixel.
TEST(Framebuffer, UnitBoxIsThePerPixelMean) {
  const std::uint32_t w = 9, h = 5;
  const auto samples = random_samples(w, h, 500, 9);
  resolve::Framebuffer fb(w, h, resolve::PixelFilterSpec{}, glm::vec4(-1.0f));
  EXPECT_TRUE(fb.uses_box_fast_path());
  std::vector<glm::dvec4> sum(std::size_t{w} * h, glm::dvec4(0.0));
  std::vector<int> count(std::size_t{w} * h, 0);
  for (const Sample& s : samples) {
    fb.add_sample(s.x, s.y, s.rgba);
    const auto p =
        static_cast<std::size_t>(std::floor(s.y)) * w + static_cast<std::size_t>(std::floor(s.x));
    sum[p] += glm::dvec4(s.rgba);
    ++count[p];
  }
  const std::vector<glm::vec4> image = fb.resolve();
  ASSERT_EQ(image.size(), std::size_t{w} * h);
  for (std::size_t p = 0; p < image.size(); ++p) {
    const glm::vec4 expected =
        count[p] == 0 ? glm::vec4(-1.0f) : glm::vec4(sum[p] / double(count[p]));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(image[p][k], expected[k], 1e-6f) << p;
  }
}

// A sample on a pixel edge goes to the pixel to the right/below, as floor() does.
TEST(Framebuffer, UnitBoxEdgesFollowFloor) {
  resolve::Framebuffer fb(4, 4, resolve::PixelFilterSpec{}, glm::vec4(0.0f));
  fb.add_sample(2.0f, 1.0f, glm::vec4(1.0f));
  EXPECT_EQ(fb.weight_sum(2, 1), 1.0);
  EXPECT_EQ(fb.weight_sum(1, 1), 0.0);
  EXPECT_EQ(fb.weight_sum(2, 0), 0.0);
  fb.add_sample_filtered(2.0f, 1.0f, glm::vec4(1.0f));
  EXPECT_EQ(fb.weight_sum(2, 1), 2.0);
  EXPECT_EQ(fb.weight_sum(1, 1), 0.0);
  EXPECT_EQ(fb.weight_sum(2, 0), 0.0);
}

// The fast path against the general path: the same sums, bit for bit.
TEST(Framebuffer, BoxFastPathEqualsTheGeneralPath) {
  const std::uint32_t w = 16, h = 11;
  resolve::Framebuffer fast(w, h, resolve::PixelFilterSpec{}, glm::vec4(0.0f));
  resolve::Framebuffer general(w, h, resolve::PixelFilterSpec{}, glm::vec4(0.0f));
  auto samples = random_samples(w, h, 5000, 21, 1.0f);
  samples.push_back({3.0f, 4.0f, glm::vec4(1.0f)});  // integer positions: pixel edges
  samples.push_back({0.0f, 0.0f, glm::vec4(0.5f)});
  samples.push_back({16.0f, 2.0f, glm::vec4(0.5f)});
  for (const Sample& s : samples) {
    fast.add_sample(s.x, s.y, s.rgba);
    general.add_sample_filtered(s.x, s.y, s.rgba);
  }
  for (std::uint32_t j = 0; j < h; ++j) {
    for (std::uint32_t i = 0; i < w; ++i) {
      EXPECT_EQ(fast.weight_sum(i, j), general.weight_sum(i, j));
      EXPECT_EQ(fast.resolved_pixel(i, j), general.resolved_pixel(i, j));
    }
  }
}

// Bands of rows resolved apart (each offered its own source rows and the one above, as the
// parallel resolve does) equal the serial box path bit for bit, including samples whose
// y + sy rounds up into the next row (and band) and samples rounding out of the frame.
TEST(Framebuffer, BandsResolvedApartEqualTheSerialBoxPath) {
  const std::uint32_t w = 7, h = 2050;  // rows near 2048: a float's y + (1 − 2^-24) rounds up
  resolve::Framebuffer serial(w, h, resolve::PixelFilterSpec{}, glm::vec4(0.0f));

  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const float almost_one = 1.0f - 0x1p-24f;
  const auto offset = [&](std::uint32_t k) { return k % 3 == 0 ? almost_one : unit(rng); };
  // Samples by source pixel, row by row, three per pixel, in the order the resolve offers them.
  std::vector<std::vector<Sample>> by_row(h);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x)
      for (std::uint32_t k = 0; k < 3; ++k)
        by_row[y].push_back({static_cast<float>(x) + offset(k),
                             static_cast<float>(y) + offset(k + 1),
                             glm::vec4(unit(rng), unit(rng), unit(rng), 1.0f)});
  std::size_t rounded_up = 0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (const Sample& s : by_row[y]) {
      serial.add_sample(s.x, s.y, s.rgba);
      rounded_up += static_cast<std::uint32_t>(s.y) != y;
    }
  ASSERT_GT(rounded_up, 0u);
  for (std::uint32_t band_rows : {1u, 5u, 16u}) {
    resolve::Framebuffer bands(w, h, resolve::PixelFilterSpec{}, glm::vec4(0.0f));
    for (std::uint32_t first = (h - 1) / band_rows * band_rows;; first -= band_rows) {
      const std::uint32_t last = std::min(h, first + band_rows);  // bands in any order
      for (std::uint32_t src = first > 0 ? first - 1 : 0; src < last; ++src)
        for (const Sample& s : by_row[src])
          bands.add_box_sample_to_rows(s.x, s.y, s.rgba, first, last);
      if (first == 0) break;
    }
    for (std::uint32_t j = 0; j < h; ++j)
      for (std::uint32_t i = 0; i < w; ++i) {
        ASSERT_EQ(bands.weight_sum(i, j), serial.weight_sum(i, j))
            << band_rows << ": " << i << ", " << j;
        ASSERT_EQ(bands.resolved_pixel(i, j), serial.resolved_pixel(i, j))
            << band_rows << ": " << i << ", " << j;
      }
  }
}

// The general path against a brute force over every (sample, pixel) pair.
TEST(Framebuffer, FilteredResolveMatchesABruteForceSum) {
  const std::uint32_t w = 12, h = 8;
  const auto samples = random_samples(w, h, 600, 33, 3.0f);
  for (const resolve::PixelFilterSpec& spec : specs) {
    SCOPED_TRACE(spec.name + " r=" + std::to_string(spec.radius));
    resolve::Framebuffer fb(w, h, spec, glm::vec4(0.25f));
    for (const Sample& s : samples) fb.add_sample(s.x, s.y, s.rgba);
    const auto filter = resolve::make_pixel_filter(spec);
    for (std::uint32_t j = 0; j < h; ++j) {
      for (std::uint32_t i = 0; i < w; ++i) {
        glm::dvec4 sum(0.0);
        double wsum = 0.0;
        for (const Sample& s : samples) {
          const double wt =
              filter->weight(static_cast<float>(i + 0.5 - s.x), static_cast<float>(j + 0.5 - s.y));
          sum += wt * glm::dvec4(s.rgba);
          wsum += wt;
        }
        EXPECT_NEAR(fb.weight_sum(i, j), wsum, 1e-9);
        const glm::vec4 expected = wsum == 0.0 ? glm::vec4(0.25f) : glm::vec4(sum / wsum);
        const glm::vec4 got = fb.resolved_pixel(i, j);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], expected[k], 1e-6f);
      }
    }
  }
}

// One sample at (2.3, 1.6), tent radius 1. Columns: centres 1.5, 2.5, 3.5 -> d = −0.8, 0.2, 1.2
// -> weights 0.2, 0.8, 0. Rows: centres 0.5, 1.5, 2.5 -> d = −1.1, −0.1, 0.9 -> 0, 0.9, 0.1.
TEST(Framebuffer, SingleTentSampleSpreadsOverItsNeighbours) {
  const glm::vec4 bg(0.1f, 0.2f, 0.3f, 0.0f);
  resolve::Framebuffer fb(5, 4, resolve::PixelFilterSpec{"tent", 1.0f}, bg);
  EXPECT_FALSE(fb.uses_box_fast_path());
  const glm::vec4 c(1.0f, 0.5f, 0.25f, 1.0f);
  fb.add_sample(2.3f, 1.6f, c);
  const double expected[4][5] = {{0, 0, 0, 0, 0},
                                 {0, 0.2 * 0.9, 0.8 * 0.9, 0, 0},
                                 {0, 0.2 * 0.1, 0.8 * 0.1, 0, 0},
                                 {0, 0, 0, 0, 0}};
  for (std::uint32_t j = 0; j < 4; ++j) {
    for (std::uint32_t i = 0; i < 5; ++i) {
      EXPECT_NEAR(fb.weight_sum(i, j), expected[j][i], 1e-6) << i << "," << j;
      EXPECT_EQ(fb.resolved_pixel(i, j), expected[j][i] > 0 ? c : bg) << i << "," << j;
    }
  }
}

TEST(Framebuffer, EmptyPixelsGetTheBackground) {
  const glm::vec4 bg(0.3f, 0.6f, 0.9f, 1.0f);
  for (const resolve::PixelFilterSpec& spec : specs) {
    resolve::Framebuffer fb(6, 6, spec, bg);
    for (const glm::vec4& p : fb.resolve()) EXPECT_EQ(p, bg);
    fb.add_sample(0.5f, 0.5f, glm::vec4(1.0f));
    EXPECT_EQ(fb.resolved_pixel(5, 5), bg);
    EXPECT_EQ(fb.resolved_pixel(0, 0), glm::vec4(1.0f));
    fb.clear();
    EXPECT_EQ(fb.resolved_pixel(0, 0), bg);
    EXPECT_EQ(fb.samples_added(), 0u);
  }
}

TEST(Framebuffer, SamplesOutsideOrNonFiniteAreDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const resolve::PixelFilterSpec& spec : specs) {
    resolve::Framebuffer fb(4, 4, spec, glm::vec4(0.0f));
    for (const auto& [x, y] : {std::pair{nan, 1.0f},
                               {1.0f, nan},
                               {inf, 1.0f},
                               {-inf, -inf},
                               {-10.0f, 1.0f},
                               {1.0f, 1e30f},
                               {-1e30f, 2.0f}}) {
      fb.add_sample(x, y, glm::vec4(1.0f));
    }
    EXPECT_EQ(fb.samples_added(), 7u);
    EXPECT_EQ(fb.samples_dropped(), 7u);
    for (std::uint32_t j = 0; j < 4; ++j) {
      for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(fb.weight_sum(i, j), 0.0);
    }
  }
  // Just outside the viewport, a wide filter still reaches the edge pixels.
  resolve::Framebuffer fb(4, 4, resolve::PixelFilterSpec{"tent", 2.0f}, glm::vec4(0.0f));
  fb.add_sample(-0.5f, 2.0f, glm::vec4(1.0f));
  EXPECT_NEAR(fb.weight_sum(0, 1), 0.5 * 0.75, 1e-6);
  EXPECT_EQ(fb.samples_dropped(), 0u);
}

TEST(Framebuffer, AccumulationIsDeterministicInTheCallersOrder) {
  const auto samples = random_samples(8, 8, 3000, 77, 1.0f);
  const auto run = [&] {
    resolve::Framebuffer fb(8, 8, resolve::PixelFilterSpec{"gaussian", 1.5f}, glm::vec4(0.0f));
    for (const Sample& s : samples) fb.add_sample(s.x, s.y, s.rgba);
    return fb.resolve();
  };
  EXPECT_EQ(run(), run());
}

TEST(Framebuffer, BadSizesAreRejected) {
  EXPECT_THROW(resolve::Framebuffer(0, 4, resolve::PixelFilterSpec{}, glm::vec4(0.0f)),
               InternalError);
  EXPECT_THROW(resolve::Framebuffer(4, 0, resolve::PixelFilterSpec{}, glm::vec4(0.0f)),
               InternalError);
  EXPECT_THROW(
      resolve::Framebuffer(4, 4, std::unique_ptr<const resolve::PixelFilter>{}, glm::vec4(0.0f)),
      InternalError);
}

}  // namespace
}  // namespace blursim
