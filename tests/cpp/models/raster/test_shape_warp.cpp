// Shutter and aperture shapes: densities, CDFs and the inverse-CDF warps
// (models/raster/shape_warp.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "models/common/isa.hpp"
#include "models/raster/sample_hash.hpp"
#include "models/raster/shape_warp.hpp"

namespace blursim::raster {
namespace {

constexpr double pi = std::numbers::pi;

// Uniform numbers for the histogram tests: a fixed counter-based stream, so the tests are
// deterministic (the chi-square bounds are 99.99% quantiles for a genuinely random stream).
float uniform(std::uint64_t i, std::uint64_t stream) {
  return raster::sample_unit_float(
      static_cast<std::uint32_t>(raster::sample_hash(stream, 7, i) >> 32));
}

// Upper bound of the chi-square statistic with `dof` degrees of freedom, about the 99.99% quantile
// (Wilson–Hilferty with z = 3.72).
double chi_square_bound(double dof) {
  const double z = 3.72;
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

struct ShutterCase {
  traces::ShutterShape shape;
  double taper;
};
const ShutterCase shutter_cases[] = {
    {traces::ShutterShape::box, 0.0},          {traces::ShutterShape::tapered_box, 0.0},
    {traces::ShutterShape::tapered_box, 1e-4}, {traces::ShutterShape::tapered_box, 0.1},
    {traces::ShutterShape::tapered_box, 0.25}, {traces::ShutterShape::tapered_box, 0.5}};

struct ApertureCase {
  traces::ApertureShape shape;
  double taper;
};
const ApertureCase aperture_cases[] = {
    {traces::ApertureShape::disk, 0.0},          {traces::ApertureShape::tapered_disk, 0.0},
    {traces::ApertureShape::tapered_disk, 1e-4}, {traces::ApertureShape::tapered_disk, 0.3},
    {traces::ApertureShape::tapered_disk, 0.7},  {traces::ApertureShape::tapered_disk, 1.0}};

// ---- Densities integrate to 1

TEST(ShapeWarp, ShutterDensityIntegratesToOneAndMatchesItsCdf) {
  for (const ShutterCase& c : shutter_cases) {
    const int n = 1'000'000;  // midpoint rule; the density is piecewise linear
    double integral = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      integral += raster::shutter_density(t, c.shape, c.taper) / n;
      if ((i + 1) % 100'000 == 0) {
        const double upto = static_cast<double>(i + 1) / n;
        EXPECT_NEAR(integral, raster::shutter_cdf(upto, c.shape, c.taper), 1e-6)
            << "taper " << c.taper;
      }
    }
    EXPECT_NEAR(integral, 1.0, 1e-6) << "taper " << c.taper;
    EXPECT_EQ(raster::shutter_density(-0.1, c.shape, c.taper), 0.0);
    EXPECT_EQ(raster::shutter_density(1.0, c.shape, c.taper), 0.0);
  }
}

TEST(ShapeWarp, TaperedBoxIsATrapezoid) {
  const double tau = 0.2;
  const double peak = 1.0 / (1.0 - tau);
  EXPECT_NEAR(raster::shutter_density(0.0, traces::ShutterShape::tapered_box, tau), 0.0, 1e-12);
  EXPECT_NEAR(raster::shutter_density(0.1, traces::ShutterShape::tapered_box, tau), 0.5 * peak,
              1e-12);
  EXPECT_NEAR(raster::shutter_density(0.5, traces::ShutterShape::tapered_box, tau), peak, 1e-12);
  EXPECT_NEAR(raster::shutter_density(0.9, traces::ShutterShape::tapered_box, tau), 0.5 * peak,
              1e-12);
  EXPECT_NEAR(raster::shutter_density(0.5, traces::ShutterShape::tapered_box, 0.5), 2.0,
              1e-12);  // triangle
}

TEST(ShapeWarp, ApertureDensityIntegratesToOne) {
  for (const ApertureCase& c : aperture_cases) {
    // Polar midpoint rule (exact in angle for a radial density), checked against the radial CDF.
    const int nr = 200'000;
    double integral = 0.0;
    for (int i = 0; i < nr; ++i) {
      const double r = (i + 0.5) / nr;
      const double theta = 0.37 * i;  // any angle: the density must be radial
      integral +=
          raster::aperture_density({r * std::cos(theta), r * std::sin(theta)}, c.shape, c.taper) *
          2.0 * pi * r / nr;
      if ((i + 1) % 20'000 == 0) {
        const double upto = static_cast<double>(i + 1) / nr;
        EXPECT_NEAR(integral, raster::aperture_radial_cdf(upto, c.shape, c.taper), 1e-6)
            << "taper " << c.taper;
      }
    }
    EXPECT_NEAR(integral, 1.0, 1e-6) << "taper " << c.taper;

    // Cartesian midpoint rule over [-1,1]², independent of the radial form; the disk's rim is a
    // jump, so only to about the cell size.
    const int n = 1000;
    const double h = 2.0 / n;
    double cartesian = 0.0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        cartesian += raster::aperture_density({-1.0 + (x + 0.5) * h, -1.0 + (y + 0.5) * h}, c.shape,
                                              c.taper) *
                     h * h;
      }
    }
    EXPECT_NEAR(cartesian, 1.0, 2e-3) << "taper " << c.taper;
    EXPECT_EQ(raster::aperture_density({0.8, 0.7}, c.shape, c.taper), 0.0);  // outside the disk
  }
}

TEST(ShapeWarp, TaperedDiskProfile) {
  const double tau = 0.4;
  const double inner =
      raster::aperture_density({0.0, 0.0}, traces::ApertureShape::tapered_disk, tau);
  EXPECT_NEAR(raster::aperture_density({0.6, 0.0}, traces::ApertureShape::tapered_disk, tau), inner,
              1e-12);
  EXPECT_NEAR(raster::aperture_density({0.0, 0.8}, traces::ApertureShape::tapered_disk, tau),
              0.5 * inner, 1e-12);
  EXPECT_NEAR(raster::aperture_density({1.0, 0.0}, traces::ApertureShape::tapered_disk, tau), 0.0,
              1e-12);
  EXPECT_NEAR(raster::aperture_density({0.3, 0.4}, traces::ApertureShape::disk, 0.0), 1.0 / pi,
              1e-15);
  // The cone (τ = 1): density 3(1 − r)/π.
  EXPECT_NEAR(raster::aperture_density({0.0, 0.25}, traces::ApertureShape::tapered_disk, 1.0),
              3.0 * 0.75 / pi, 1e-12);
}

// ---- The hard shapes: identity and the concentric map

TEST(ShapeWarp, BoxShutterIsTheIdentity) {
  for (int i = 0; i < 1000; ++i) {
    const float xi = uniform(static_cast<std::uint64_t>(i), 1);
    EXPECT_EQ(raster::warp_shutter(xi, traces::ShutterShape::box, 0.3f), xi);
    EXPECT_EQ(raster::warp_shutter(xi, traces::ShutterShape::tapered_box, 0.0f), xi);
  }
}

TEST(ShapeWarp, DiskApertureIsTheConcentricMap) {
  for (int i = 0; i < 1000; ++i) {
    const glm::vec2 xi(uniform(static_cast<std::uint64_t>(i), 2),
                       uniform(static_cast<std::uint64_t>(i), 3));
    const glm::vec2 expected(raster::concentric_disk(glm::dvec2(xi)));
    EXPECT_EQ(raster::warp_aperture(xi, traces::ApertureShape::disk, 0.5f), expected);
    EXPECT_EQ(raster::warp_aperture(xi, traces::ApertureShape::tapered_disk, 0.0f), expected);
  }
}

// The disk's warp evaluates sin and cos by series instead of the library, and must still round to
// the very floats the library gives, one point at a time and in batches on every instruction set:
// on 2^21 random points, and where the map turns: the centre and its neighbours, the square's
// diagonals (the branch changes), its edges and corners.
TEST(ShapeWarp, DiskApertureWithoutTheLibraryGivesTheLibrarysFloats) {
  std::vector<float> xu, xv;
  for (std::uint64_t i = 0; i < (1u << 21); ++i) {
    xu.push_back(uniform(i, 4));
    xv.push_back(uniform(i, 5));
  }
  const float edges[] = {
      0.0f,  0x1p-24f,      0.25f, std::nextafter(0.5f, 0.0f), 0.5f, std::nextafter(0.5f, 1.0f),
      0.75f, 0x1.fffffep-1f};
  for (float x : edges) {
    for (float y : edges) {
      xu.push_back(x);
      xv.push_back(y);
    }
  }
  for (std::uint64_t i = 0; i < 4096; ++i) {
    const float x = uniform(i, 6);
    for (const float y : {x, 1.0f - x, std::nextafter(x, 1.0f)}) {  // a = b, a = −b, beside a = b
      xu.push_back(x);
      xv.push_back(y);
    }
  }
  xu.push_back(0.5f);  // an odd count: the batch's scalar tail
  xv.push_back(0.3f);
  const std::size_t n = xu.size();
  std::vector<glm::vec2> expected(n);
  for (std::size_t i = 0; i < n; ++i)
    expected[i] = glm::vec2(raster::concentric_disk(glm::dvec2(xu[i], xv[i])));
  const auto count_differences = [&](const char* what, auto&& warped) {
    std::size_t differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec2 got = warped(i);
      if (got != expected[i] && differ++ < 5) {
        ADD_FAILURE() << what << ", xi = (" << xu[i] << ", " << xv[i] << "): (" << got.x << ", "
                      << got.y << ") instead of (" << expected[i].x << ", " << expected[i].y << ")";
      }
    }
    EXPECT_EQ(differ, 0u) << what << ", of " << n << " points";
  };
  count_differences("one at a time", [&](std::size_t i) {
    return raster::warp_aperture({xu[i], xv[i]}, traces::ApertureShape::disk, 0.0f);
  });
  std::vector<float> u(n), v(n);
  for (const Isa isa : kAllIsas) {
    limit_isa(isa);
    raster::warp_apertures(xu, xv, traces::ApertureShape::disk, 0.0f, u, v);
    count_differences(isa_name(isa).data(), [&](std::size_t i) { return glm::vec2(u[i], v[i]); });
  }
  limit_isa(kWidestIsa);
}

TEST(ShapeWarp, ConcentricMapLandmarks) {
  const auto near = [](glm::dvec2 a, glm::dvec2 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(raster::concentric_disk({0.5, 0.5}), {0.0, 0.0}));
  EXPECT_TRUE(near(raster::concentric_disk({1.0, 0.5}), {1.0, 0.0}));
  EXPECT_TRUE(near(raster::concentric_disk({0.5, 1.0}), {0.0, 1.0}));
  EXPECT_TRUE(near(raster::concentric_disk({0.0, 0.5}), {-1.0, 0.0}));
  EXPECT_TRUE(near(raster::concentric_disk({0.5, 0.0}), {0.0, -1.0}));
  EXPECT_TRUE(near(raster::concentric_disk({1.0, 1.0}), {std::sqrt(0.5), std::sqrt(0.5)}));
  // Concentric squares go to circles: the radius is the square's Chebyshev distance to the centre.
  EXPECT_NEAR(glm::length(raster::concentric_disk({0.75, 0.6})), 0.5, 1e-12);
  EXPECT_NEAR(glm::length(raster::concentric_disk({0.55, 0.25})), 0.5, 1e-12);
}

// Uniform in the square → uniform on the disk: equal-area bins (rings of equal area × sectors).
TEST(ShapeWarp, ConcentricMapIsAreaPreserving) {
  const int rings = 8;
  const int sectors = 16;
  const int n = 1 << 18;
  std::vector<int> count(static_cast<std::size_t>(rings * sectors), 0);
  for (int i = 0; i < n; ++i) {
    const glm::dvec2 p = raster::concentric_disk(
        {uniform(static_cast<std::uint64_t>(i), 4), uniform(static_cast<std::uint64_t>(i), 5)});
    const double r2 = glm::dot(p, p);
    ASSERT_LE(r2, 1.0 + 1e-12);
    const int ring = std::min(rings - 1, static_cast<int>(r2 * rings));
    const double angle = std::atan2(p.y, p.x) + pi;
    const int sector = std::min(sectors - 1, static_cast<int>(angle / (2.0 * pi) * sectors));
    ++count[ring * sectors + sector];
  }
  const double expected = static_cast<double>(n) / (rings * sectors);
  double chi2 = 0.0;
  for (const int c : count) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, chi_square_bound(rings * sectors - 1));
}

// ---- The inverse CDFs are exact

TEST(ShapeWarp, ShutterWarpInvertsTheCdf) {
  for (const ShutterCase& c : shutter_cases) {
    float previous = 0.0f;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
      const float xi = static_cast<float>(i) / n;
      const float t = raster::warp_shutter(xi, c.shape, static_cast<float>(c.taper));
      ASSERT_GE(t, 0.0f);
      ASSERT_LT(t, 1.0f);
      ASSERT_GE(t, previous) << "monotone";
      previous = t;
      // The float result is within half an ulp of the exact inverse; the CDF's slope is ≤ 2.
      ASSERT_NEAR(raster::shutter_cdf(t, c.shape, static_cast<float>(c.taper)), xi, 1e-6)
          << "taper " << c.taper << " xi " << xi;
    }
    const float top = raster::warp_shutter(0x1.fffffep-1f, c.shape, static_cast<float>(c.taper));
    EXPECT_LT(top, 1.0f);
  }
}

TEST(ShapeWarp, ApertureWarpInvertsTheRadialCdfAndKeepsTheAngle) {
  for (const ApertureCase& c : aperture_cases) {
    const auto taper = static_cast<float>(c.taper);
    for (int i = 0; i < 20000; ++i) {
      const glm::vec2 xi(uniform(static_cast<std::uint64_t>(i), 6),
                         uniform(static_cast<std::uint64_t>(i), 7));
      const glm::dvec2 square_image = raster::concentric_disk(glm::dvec2(xi));
      const glm::dvec2 p(raster::warp_aperture(xi, c.shape, taper));
      const double r = glm::length(p);
      ASSERT_LE(r, 1.0 + 1e-6);
      const double y = glm::dot(square_image, square_image);  // the concentric radius' CDF value
      ASSERT_NEAR(raster::aperture_radial_cdf(r, c.shape, taper), y, 1e-6)
          << "taper " << c.taper << " xi " << xi.x << "," << xi.y;
      if (r > 1e-3) {
        const double cross = square_image.x * p.y - square_image.y * p.x;
        ASSERT_NEAR(cross / (r * glm::length(square_image)), 0.0, 1e-5) << "angle kept";
        ASSERT_GT(glm::dot(square_image, p), 0.0);
      }
    }
    // The rim and the centre.
    EXPECT_NEAR(glm::length(glm::dvec2(raster::warp_aperture({0.0f, 0.5f}, c.shape, taper))), 1.0,
                1e-6);
    EXPECT_EQ(raster::warp_aperture({0.5f, 0.5f}, c.shape, taper), glm::vec2(0.0f));
  }
}

// ---- Histograms of warped samples against the analytic densities (chi-square)

TEST(ShapeWarp, WarpedShutterSamplesFollowTheDensity) {
  for (const ShutterCase& c : shutter_cases) {
    const int bins = 64;
    const int n = 1 << 20;
    std::vector<int> count(bins, 0);
    for (int i = 0; i < n; ++i) {
      const float t = raster::warp_shutter(uniform(static_cast<std::uint64_t>(i), 8), c.shape,
                                           static_cast<float>(c.taper));
      ++count[std::min(bins - 1, static_cast<int>(static_cast<double>(t) * bins))];
    }
    double chi2 = 0.0;
    int dof = -1;
    for (int b = 0; b < bins; ++b) {
      // Bin probability from the density by quadrature (not from the CDF the warp inverts).
      double p = 0.0;
      const int q = 256;
      for (int k = 0; k < q; ++k) {
        p += raster::shutter_density((b + (k + 0.5) / q) / bins, c.shape, c.taper) / (bins * q);
      }
      const double expected = p * n;
      if (expected < 5.0) {
        EXPECT_LE(count[b], 5 + static_cast<int>(4 * expected)) << "bin " << b;
        continue;
      }
      chi2 += (count[b] - expected) * (count[b] - expected) / expected;
      ++dof;
    }
    EXPECT_LT(chi2, chi_square_bound(dof)) << "taper " << c.taper;
  }
}

TEST(ShapeWarp, WarpedApertureSamplesFollowTheDensity) {
  for (const ApertureCase& c : aperture_cases) {
    const int rings = 24;
    const int sectors = 12;
    const int n = 1 << 19;
    std::vector<int> count(static_cast<std::size_t>(rings * sectors), 0);
    for (int i = 0; i < n; ++i) {
      const glm::vec2 xi(uniform(static_cast<std::uint64_t>(i), 9),
                         uniform(static_cast<std::uint64_t>(i), 10));
      const glm::dvec2 p(raster::warp_aperture(xi, c.shape, static_cast<float>(c.taper)));
      const int ring = std::min(rings - 1, static_cast<int>(glm::length(p) * rings));
      const double angle = std::atan2(p.y, p.x) + pi;
      const int sector = std::min(sectors - 1, static_cast<int>(angle / (2.0 * pi) * sectors));
      ++count[ring * sectors + sector];
    }
    double chi2 = 0.0;
    int dof = -1;
    for (int ring = 0; ring < rings; ++ring) {
      // Ring probability from the density by polar quadrature; sectors share it equally.
      double p = 0.0;
      const int q = 512;
      for (int k = 0; k < q; ++k) {
        const double r = (ring + (k + 0.5) / q) / rings;
        p += raster::aperture_density({r, 0.0}, c.shape, c.taper) * 2.0 * pi * r / (rings * q);
      }
      const double expected = p * n / sectors;
      for (int s = 0; s < sectors; ++s) {
        const int observed = count[ring * sectors + s];
        if (expected < 5.0) {
          EXPECT_LE(observed, 5 + static_cast<int>(4 * expected));
          continue;
        }
        chi2 += (observed - expected) * (observed - expected) / expected;
        ++dof;
      }
    }
    EXPECT_LT(chi2, chi_square_bound(dof)) << "taper " << c.taper;
  }
}

// Out-of-range tapers are clamped into range, never a NaN.
TEST(ShapeWarp, TapersAreClamped) {
  EXPECT_EQ(raster::warp_shutter(0.3f, traces::ShutterShape::tapered_box, 0.9f),
            raster::warp_shutter(0.3f, traces::ShutterShape::tapered_box, 0.5f));
  EXPECT_EQ(raster::warp_shutter(0.3f, traces::ShutterShape::tapered_box, -1.0f), 0.3f);
  EXPECT_EQ(raster::warp_aperture({0.7f, 0.2f}, traces::ApertureShape::tapered_disk, 3.0f),
            raster::warp_aperture({0.7f, 0.2f}, traces::ApertureShape::tapered_disk, 1.0f));
  EXPECT_EQ(raster::warp_shutter(0.3f, traces::ShutterShape::tapered_box, std::nanf("")), 0.3f);
}

}  // namespace
}  // namespace blursim::raster
