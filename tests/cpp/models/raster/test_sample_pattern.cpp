// Per-pixel sample patterns (models/raster/sample_pattern.hpp): determinism, decorrelation,
// ranges, the dimensions that are not drawn, consistency across effects, stratification.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "models/common/errors.hpp"
#include "models/raster/sample_pattern.hpp"

namespace blursim::raster {
namespace {

constexpr raster::PatternKind all_kinds[] = {
    raster::PatternKind::sobol, raster::PatternKind::random, raster::PatternKind::jittered};
constexpr raster::SampleDims all_dims[] = {
    {false, false}, {true, false}, {false, true}, {true, true}};
constexpr raster::SampleDims full{true, true};

std::string name(raster::PatternKind kind) {
  switch (kind) {
    case raster::PatternKind::sobol:
      return "sobol";
    case raster::PatternKind::random:
      return "random";
    case raster::PatternKind::jittered:
      return "jittered";
  }
  return "?";
}

raster::PatternSettings settings(raster::PatternKind kind, std::uint32_t spp,
                                 std::uint64_t seed = 7) {
  raster::PatternSettings s;
  s.kind = kind;
  s.spp = spp;
  s.seed = seed;
  return s;
}

std::vector<raster::Sample5D> samples(const raster::SamplePattern& pattern, std::uint32_t px,
                                      std::uint32_t py, raster::SampleDims dims = full) {
  std::vector<raster::Sample5D> out(pattern.spp());
  pattern.pixel_samples(px, py, dims, out);
  return out;
}

TEST(SamplePattern, DefaultsAreSobolBoxDisk) {
  const raster::PatternSettings s;
  EXPECT_EQ(s.kind, raster::PatternKind::sobol);
  EXPECT_EQ(s.shutter, traces::ShutterShape::box);
  EXPECT_EQ(s.aperture, traces::ApertureShape::disk);
  EXPECT_EQ(s.t_ref, 0.5f);
}

TEST(SamplePattern, DeterministicForASeedAndIndependentOfCallOrder) {
  for (const raster::PatternKind kind : all_kinds) {
    const raster::SamplePattern a(settings(kind, 16));
    const raster::SamplePattern b(settings(kind, 16));
    // a visits pixels forwards, b backwards; every pixel's samples are the same.
    std::vector<std::vector<raster::Sample5D>> forward;
    for (std::uint32_t p = 0; p < 64; ++p) forward.push_back(samples(a, p % 8, p / 8));
    for (std::uint32_t p = 64; p-- > 0;) {
      EXPECT_EQ(samples(b, p % 8, p / 8), forward[p]) << name(kind) << " pixel " << p;
    }
    EXPECT_EQ(samples(a, 3, 5), forward[5 * 8 + 3]) << name(kind) << ": repeat call";
  }
}

// Counts coordinates that are equal between two sample sets of the same size.
int equal_values(const std::vector<raster::Sample5D>& a, const std::vector<raster::Sample5D>& b) {
  int equal = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    equal += (a[i].sx == b[i].sx) + (a[i].sy == b[i].sy) + (a[i].u == b[i].u) + (a[i].v == b[i].v) +
             (a[i].t == b[i].t);
  }
  return equal;
}

TEST(SamplePattern, DifferentSeedsGiveDifferentSamples) {
  for (const raster::PatternKind kind : all_kinds) {
    const raster::SamplePattern a(settings(kind, 16, 1));
    const raster::SamplePattern b(settings(kind, 16, 2));
    EXPECT_LE(equal_values(samples(a, 10, 20), samples(b, 10, 20)), 2) << name(kind);
  }
}

TEST(SamplePattern, PixelsAreDecorrelated) {
  for (const raster::PatternKind kind : all_kinds) {
    const raster::SamplePattern pattern(settings(kind, 16));
    const auto base = samples(pattern, 100, 100);
    for (const auto& [dx, dy] : {std::pair{1u, 0u}, {0u, 1u}, {1u, 1u}, {64u, 0u}, {0u, 4096u}}) {
      EXPECT_LE(equal_values(base, samples(pattern, 100 + dx, 100 + dy)), 2)
          << name(kind) << " offset " << dx << "," << dy;
    }
    // Swapped coordinates are a different pixel.
    EXPECT_LE(equal_values(samples(pattern, 3, 9), samples(pattern, 9, 3)), 2) << name(kind);
  }
}

// Unscrambled, sample 0 of every pixel would be the Sobol point 0 = (0, 0, ...). Scrambled per
// pixel, sample i over many pixels is uniform in every dimension, and neighbours are uncorrelated.
TEST(SamplePattern, SampleIOverPixelsIsUniformAndUncorrelated) {
  for (const raster::PatternKind kind : all_kinds) {
    const raster::SamplePattern pattern(settings(kind, 4));
    const int w = 64;
    const int bins = 16;
    for (std::size_t i = 0; i < 4; ++i) {
      std::vector<int> count_x(bins, 0);
      std::vector<int> count_t(bins, 0);
      double sum_xy = 0.0;
      double sum_x = 0.0;
      for (int py = 0; py < w; ++py) {
        float left = 0.0f;
        for (int px = 0; px < w; ++px) {
          const raster::Sample5D s =
              samples(pattern, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py))[i];
          ++count_x[static_cast<int>(s.sx * bins)];
          ++count_t[static_cast<int>(s.t * bins)];
          if (px > 0) {
            sum_xy += (s.sx - 0.5) * (left - 0.5);
            sum_x += 1.0;
          }
          left = s.sx;
        }
      }
      const double expected = static_cast<double>(w * w) / bins;
      double chi2_x = 0.0;
      double chi2_t = 0.0;
      for (int b = 0; b < bins; ++b) {
        chi2_x += (count_x[b] - expected) * (count_x[b] - expected) / expected;
        chi2_t += (count_t[b] - expected) * (count_t[b] - expected) / expected;
      }
      EXPECT_LT(chi2_x, 45.0) << name(kind) << " sample " << i;  // dof 15, p ≈ 1e-4
      EXPECT_LT(chi2_t, 45.0) << name(kind) << " sample " << i;
      // Correlation of horizontal neighbours: variance of a uniform is 1/12; |ρ| < 0.06 is
      // about 4 sd for 4032 pairs.
      EXPECT_LT(std::abs(sum_xy / sum_x * 12.0), 0.07) << name(kind) << " sample " << i;
    }
  }
}

TEST(SamplePattern, RangesForEveryKindShapeAndSpp) {
  for (const raster::PatternKind kind : all_kinds) {
    for (const std::uint32_t spp : {1u, 2u, 3u, 5u, 16u, 17u, 63u, 64u}) {
      raster::PatternSettings s = settings(kind, spp);
      s.shutter = traces::ShutterShape::tapered_box;
      s.shutter_taper = 0.5f;
      s.aperture = traces::ApertureShape::tapered_disk;
      s.aperture_taper = 0.6f;
      for (const bool tapered : {false, true}) {
        if (!tapered) s = settings(kind, spp);
        const raster::SamplePattern pattern(s);
        for (std::uint32_t p = 0; p < 200; ++p) {
          for (const raster::Sample5D& x : samples(pattern, p * 7919u, p * 104729u)) {
            ASSERT_GE(x.sx, 0.0f);
            ASSERT_LT(x.sx, 1.0f);
            ASSERT_GE(x.sy, 0.0f);
            ASSERT_LT(x.sy, 1.0f);
            ASSERT_GE(x.t, 0.0f);
            ASSERT_LT(x.t, 1.0f);
            ASSERT_LE(x.u * x.u + x.v * x.v, 1.0f + 1e-6f);
            ASSERT_TRUE(std::isfinite(x.u) && std::isfinite(x.v));
          }
        }
      }
    }
  }
}

TEST(SamplePattern, DimensionsNotDrawnTakeTheReferenceValues) {
  for (const raster::PatternKind kind : all_kinds) {
    raster::PatternSettings s = settings(kind, 16);
    s.t_ref = 0.3125f;
    const raster::SamplePattern pattern(s);
    for (const raster::SampleDims dims : all_dims) {
      int moved = 0;
      for (const raster::Sample5D& x : samples(pattern, 5, 6, dims)) {
        if (!dims.time) {
          EXPECT_EQ(x.t, 0.3125f);
        }
        if (!dims.lens) {
          EXPECT_EQ(x.u, 0.0f);
          EXPECT_EQ(x.v, 0.0f);
        }
        moved += (dims.time && x.t != 0.3125f) + (dims.lens && x.u != 0.0f);
      }
      if (dims.time || dims.lens) {
        EXPECT_GT(moved, 8) << name(kind) << ": drawn dims vary";
      }
    }
  }
}

// The consistency property: a drawn group has the same values whatever else is drawn, so a
// motion-only run and a 5D run see the same (sx, sy, t), a defocus-only run the same (u, v).
TEST(SamplePattern, DrawnDimensionsDoNotDependOnTheOthers) {
  for (const raster::PatternKind kind : all_kinds) {
    for (const std::uint32_t spp : {1u, 7u, 16u, 64u}) {
      raster::PatternSettings s = settings(kind, spp);
      s.shutter = traces::ShutterShape::tapered_box;
      s.shutter_taper = 0.2f;
      const raster::SamplePattern pattern(s);
      for (std::uint32_t p = 0; p < 20; ++p) {
        const auto all = samples(pattern, p, 2 * p, {true, true});
        const auto motion = samples(pattern, p, 2 * p, {true, false});
        const auto defocus = samples(pattern, p, 2 * p, {false, true});
        const auto none = samples(pattern, p, 2 * p, {false, false});
        for (std::uint32_t i = 0; i < spp; ++i) {
          for (const auto* other : {&motion, &defocus, &none}) {
            ASSERT_EQ((*other)[i].sx, all[i].sx) << name(kind);
            ASSERT_EQ((*other)[i].sy, all[i].sy) << name(kind);
          }
          ASSERT_EQ(motion[i].t, all[i].t) << name(kind);
          ASSERT_EQ(defocus[i].u, all[i].u) << name(kind);
          ASSERT_EQ(defocus[i].v, all[i].v) << name(kind);
        }
      }
    }
  }
}

// Sobol and random samples are points of one per-pixel sequence: a pattern with fewer samples
// per pixel takes the first samples of a larger one.
TEST(SamplePattern, SobolAndRandomSmallerSppArePrefixes) {
  for (const raster::PatternKind kind : {raster::PatternKind::sobol, raster::PatternKind::random}) {
    const raster::SamplePattern big(settings(kind, 64));
    for (const std::uint32_t spp : {1u, 4u, 16u, 33u}) {
      const raster::SamplePattern small(settings(kind, spp));
      const auto a = samples(small, 12, 34);
      const auto b = samples(big, 12, 34);
      for (std::uint32_t i = 0; i < spp; ++i) EXPECT_EQ(a[i], b[i]) << name(kind) << " " << i;
    }
  }
}

// Owen scrambling keeps the (0,m,2)-net property: in every pixel, the first 2^k samples' (sx, sy)
// hold one point in each elementary interval of 2^a × 2^(k−a) cells, for every a. The floats hold
// the 24 leading bits of the scrambled fractions exactly, so the cell is a plain floor.
TEST(SamplePattern, SobolPixelPrefixesAre02Nets) {
  const raster::SamplePattern pattern(settings(raster::PatternKind::sobol, 64, 99));
  for (std::uint32_t p = 0; p < 256; ++p) {
    const auto s = samples(pattern, p % 16, p / 16);
    for (unsigned k = 0; k <= 6; ++k) {
      const std::uint32_t n = 1u << k;
      for (unsigned a = 0; a <= k; ++a) {
        std::vector<int> count(n, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
          const auto cx =
              static_cast<std::uint32_t>(std::floor(s[i].sx * static_cast<float>(1u << a)));
          const auto cy =
              static_cast<std::uint32_t>(std::floor(s[i].sy * static_cast<float>(1u << (k - a))));
          ++count[(cx << (k - a)) | cy];
        }
        for (const int c : count) ASSERT_EQ(c, 1) << "pixel " << p << " k " << k << " a " << a;
      }
    }
    // The shutter dimension alone is stratified too: each 2^k prefix has one t per 1/2^k.
    for (unsigned k = 0; k <= 6; ++k) {
      const std::uint32_t n = 1u << k;
      std::vector<int> count(n, 0);
      for (std::uint32_t i = 0; i < n; ++i)
        ++count[static_cast<std::uint32_t>(s[i].t * static_cast<float>(n))];
      for (const int c : count) ASSERT_EQ(c, 1) << "t, pixel " << p << " k " << k;
    }
  }
}

// Jittered: one sample per cell of the m×n grid (m the largest divisor of N not above √N), and
// one per column and per row of width 1/N (N-rooks); t (box shutter) one per 1/N stratum.
TEST(SamplePattern, JitteredIsMultiJittered) {
  for (const std::uint32_t spp : {1u, 2u, 3u, 4u, 6u, 8u, 12u, 16u, 17u, 36u, 64u}) {
    std::uint32_t m = 1;
    for (std::uint32_t c = 1; c * c <= spp; ++c) {
      if (spp % c == 0) m = c;
    }
    const std::uint32_t n = spp / m;
    const raster::SamplePattern pattern(settings(raster::PatternKind::jittered, spp));
    for (std::uint32_t p = 0; p < 50; ++p) {
      const auto s = samples(pattern, p, 1000 - p);
      std::vector<int> cells(spp, 0);
      std::vector<int> columns(spp, 0);
      std::vector<int> rows(spp, 0);
      std::vector<int> times(spp, 0);
      for (const raster::Sample5D& x : s) {
        const double fx = x.sx;
        const double fy = x.sy;
        ++cells[static_cast<std::uint32_t>(fy * n) * m + static_cast<std::uint32_t>(fx * m)];
        ++columns[static_cast<std::uint32_t>(fx * spp)];
        ++rows[static_cast<std::uint32_t>(fy * spp)];
        ++times[static_cast<std::uint32_t>(static_cast<double>(x.t) * spp)];
      }
      for (std::uint32_t c = 0; c < spp; ++c) {
        ASSERT_EQ(cells[c], 1) << spp << " spp, pixel " << p << ", cell " << c;
        ASSERT_EQ(columns[c], 1) << spp << " spp, pixel " << p << ", column " << c;
        ASSERT_EQ(rows[c], 1) << spp << " spp, pixel " << p << ", row " << c;
        ASSERT_EQ(times[c], 1) << spp << " spp, pixel " << p << ", time stratum " << c;
      }
    }
  }
}

// The pattern's lens and shutter samples follow the configured shapes: radial CDF and shutter CDF
// against the empirical ones over many pixels (Kolmogorov–Smirnov distance).
TEST(SamplePattern, LensAndShutterFollowTheShapes) {
  for (const raster::PatternKind kind : all_kinds) {
    raster::PatternSettings s = settings(kind, 16);
    s.shutter = traces::ShutterShape::tapered_box;
    s.shutter_taper = 0.35f;
    s.aperture = traces::ApertureShape::tapered_disk;
    s.aperture_taper = 0.8f;
    const raster::SamplePattern pattern(s);
    std::vector<double> radius;
    std::vector<double> time;
    for (std::uint32_t p = 0; p < 2048; ++p) {
      for (const raster::Sample5D& x : samples(pattern, p % 64, p / 64)) {
        radius.push_back(std::hypot(x.u, x.v));
        time.push_back(x.t);
      }
    }
    const auto ks = [](std::vector<double> v, auto&& cdf) {
      std::sort(v.begin(), v.end());
      double d = 0.0;
      const auto n = static_cast<double>(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double f = cdf(v[i]);
        d = std::max({d, std::abs(f - static_cast<double>(i) / n),
                      std::abs(f - static_cast<double>(i + 1) / n)});
      }
      return d;
    };
    // 1.95/√n is the 0.1% critical value for independent samples; stratified ones do better.
    const double bound = 1.95 / std::sqrt(static_cast<double>(radius.size()));
    EXPECT_LT(
        ks(radius,
           [&](double r) { return raster::aperture_radial_cdf(r, s.aperture, s.aperture_taper); }),
        bound)
        << name(kind);
    EXPECT_LT(
        ks(time, [&](double t) { return raster::shutter_cdf(t, s.shutter, s.shutter_taper); }),
        bound)
        << name(kind);
  }
}

TEST(SamplePattern, OneAndSixtyFourSamples) {
  for (const raster::PatternKind kind : all_kinds) {
    const raster::SamplePattern one(settings(kind, 1));
    const raster::SamplePattern many(settings(kind, 64));
    EXPECT_EQ(one.spp(), 1u);
    EXPECT_EQ(many.spp(), 64u);
    const auto a = samples(one, 2, 3);
    ASSERT_EQ(a.size(), 1u);
    const auto b = samples(many, 2, 3);
    ASSERT_EQ(b.size(), 64u);
    // 64 samples: mean position near the pixel centre (stratified patterns much closer than
    // random), lens samples spread over the disk.
    double mx = 0.0;
    double mt = 0.0;
    double r2 = 0.0;
    for (const raster::Sample5D& x : b) {
      mx += x.sx / 64.0;
      mt += x.t / 64.0;
      r2 += (x.u * x.u + x.v * x.v) / 64.0;
    }
    const double tolerance = kind == raster::PatternKind::random ? 0.15 : 0.03;
    EXPECT_NEAR(mx, 0.5, tolerance) << name(kind);
    EXPECT_NEAR(mt, 0.5, tolerance) << name(kind);
    EXPECT_NEAR(r2, 0.5, tolerance) << name(kind);  // E|uv|² = 1/2 on the uniform disk
  }
}

TEST(SamplePattern, RejectsBadSettings) {
  const auto bad = [](auto&& change) {
    raster::PatternSettings s;
    change(s);
    EXPECT_THROW(raster::SamplePattern{s}, InternalError);
  };
  bad([](raster::PatternSettings& s) { s.spp = 0; });
  bad([](raster::PatternSettings& s) { s.spp = 65; });
  bad([](raster::PatternSettings& s) { s.shutter_taper = 0.6f; });
  bad([](raster::PatternSettings& s) { s.shutter_taper = -0.1f; });
  bad([](raster::PatternSettings& s) { s.aperture_taper = 1.5f; });
  bad([](raster::PatternSettings& s) {
    s.aperture_taper = std::numeric_limits<float>::quiet_NaN();
  });
  bad([](raster::PatternSettings& s) { s.t_ref = 1.0f; });
  bad([](raster::PatternSettings& s) { s.t_ref = -0.25f; });
  bad([](raster::PatternSettings& s) { s.kind = static_cast<raster::PatternKind>(9); });
  bad([](raster::PatternSettings& s) { s.shutter = static_cast<traces::ShutterShape>(9); });
  bad([](raster::PatternSettings& s) { s.aperture = static_cast<traces::ApertureShape>(9); });
  try {
    raster::PatternSettings s;
    s.spp = 100;
    raster::SamplePattern pattern(s);
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("spp = 100"), std::string::npos) << e.what();
  }

  const raster::SamplePattern pattern(settings(raster::PatternKind::sobol, 16));
  std::vector<raster::Sample5D> wrong(8);
  EXPECT_THROW(pattern.pixel_samples(0, 0, full, wrong), InternalError);
}

}  // namespace
}  // namespace blursim::raster
