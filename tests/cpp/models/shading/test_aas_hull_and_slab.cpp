// The geometric pieces of MODEL.md §5 against brute force: the distance from 0 to the hull of the
// vertex motions, and E(θ, h), the extent along e∥ of a disk cut by a slab.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "models/shading/aas_setup.hpp"

namespace blursim::shading {
namespace {

// min |p| over the triangle, by a dense barycentric lattice (and the vertices and edges).
double brute_hull_distance(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  constexpr int n = 400;
  double best = 1e300;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n - i; ++j) {
      const double a = double(i) / n, b = double(j) / n, c = 1.0 - a - b;
      const double px = a * x[0] + b * x[1] + c * x[2], py = a * y[0] + b * y[1] + c * y[2];
      best = std::min(best, std::hypot(px, py));
    }
  return best;
}

TEST(AasHull, DistanceMatchesDenseBarycentricSearch) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-40.0, 60.0);
  for (int trial = 0; trial < 200; ++trial) {
    const std::array<double, 3> x{u(rng), u(rng), u(rng)}, y{u(rng), u(rng), u(rng)};
    const auto got = shading::hull_nearest_to_origin<double>(x, y);
    const double want = brute_hull_distance(x, y);
    // The lattice spacing bounds the brute force's error from above.
    EXPECT_NEAR(got.distance, want, 100.0 * 1.5 / 400.0) << "trial " << trial;
    EXPECT_LE(got.distance, want + 1e-9);
    EXPECT_NEAR(std::hypot(got.x, got.y), got.distance, 1e-9);
  }
}

TEST(AasHull, RotationAboutAnInteriorPointContainsZero) {
  // Velocities of a rigid rotation about the centroid: ω × (p − c) sum to zero, so 0 is inside.
  const std::array<double, 3> px{0, 10, 3}, py{0, 1, 8};
  const double cx = 13.0 / 3, cy = 3.0;
  std::array<double, 3> mx{}, my{};
  for (int i = 0; i < 3; ++i) {
    mx[i] = -(py[i] - cy);
    my[i] = px[i] - cx;
  }
  EXPECT_EQ(shading::hull_nearest_to_origin<double>(mx, my).distance, 0.0);
}

TEST(AasHull, ZoomAboutAnInteriorPointContainsZero) {
  const std::array<double, 3> mx{-5, 5, 0}, my{-3, -3, 6};
  EXPECT_EQ(shading::hull_nearest_to_origin<double>(mx, my).distance, 0.0);
}

TEST(AasHull, CoincidentPointsGiveTheirDistance) {
  const auto r = shading::hull_nearest_to_origin<double>({3, 3, 3}, {4, 4, 4});
  EXPECT_DOUBLE_EQ(r.distance, 5.0);
  EXPECT_DOUBLE_EQ(r.x, 3.0);
  EXPECT_DOUBLE_EQ(r.y, 4.0);
}

TEST(AasHull, SegmentThroughZeroGivesZero) {
  EXPECT_EQ(shading::hull_nearest_to_origin<double>({-2, 4, 1}, {-1, 2, 0.5}).distance, 0.0);
}

TEST(AasHull, SegmentBesideZeroGivesItsDistance) {
  // Collinear points on the line y = 2: the nearest point is (0, 2).
  const auto r = shading::hull_nearest_to_origin<double>({-3, 5, 1}, {2, 2, 2});
  EXPECT_DOUBLE_EQ(r.distance, 2.0);
  EXPECT_NEAR(r.x, 0.0, 1e-12);
}

TEST(AasHull, ZeroOnAVertexOrAnEdgeGivesZero) {
  EXPECT_EQ(shading::hull_nearest_to_origin<double>({0, 4, 1}, {0, 1, 5}).distance, 0.0);
  EXPECT_EQ(shading::hull_nearest_to_origin<double>({-2, 2, 0}, {0, 0, 5}).distance, 0.0);
}

// max ω·e∥ over the disk |ω| ≤ ρ cut by the slab |ω·n| ≤ h, n at angle θ to e∥ = (1, 0). The
// maximum of a linear function over a convex set is on its boundary: search the circle's arcs
// inside the slab and the slab's two edge lines inside the disk, densely.
double brute_slab_extent(double rho, double theta, double h) {
  const double nx = std::cos(theta), ny = std::sin(theta);
  constexpr int n = 200000;
  double best = -1.0;
  for (int a = 0; a < n; ++a) {
    const double phi = 2.0 * std::numbers::pi * a / n;
    const double wx = rho * std::cos(phi), wy = rho * std::sin(phi);
    if (std::abs(wx * nx + wy * ny) <= h) best = std::max(best, wx);
  }
  for (double side : {-1.0, 1.0})
    for (int a = 0; a <= n; ++a) {
      const double s = rho * (2.0 * a / n - 1.0);  // along the edge line, from its foot point
      const double wx = side * h * nx - s * ny, wy = side * h * ny + s * nx;
      if (wx * wx + wy * wy <= rho * rho) best = std::max(best, wx);
    }
  return best;
}

TEST(AasSlab, ExtentMatchesDenseBoundarySearch) {
  for (double theta : {0.0, 0.2, 0.7, 1.2, 1.5, std::numbers::pi / 2})
    for (double h : {0.01, 0.1, 0.3, 0.49, 0.6}) {
      const double want = brute_slab_extent(0.5, theta, h);
      const double got = shading::slab_extent<double>(0.5, std::cos(theta), std::sin(theta), h);
      EXPECT_NEAR(got, want, 1e-4) << "theta " << theta << " h " << h;
    }
}

TEST(AasSlab, LimitsAreTheSlabAndTheDisk) {
  EXPECT_DOUBLE_EQ(shading::slab_extent<double>(0.5, 1.0, 0.0, 0.1), 0.1);  // motion along e∥: h
  EXPECT_DOUBLE_EQ(shading::slab_extent<double>(0.5, 0.0, 1.0, 0.1),
                   0.5);  // across: the whole disk
  EXPECT_DOUBLE_EQ(shading::slab_extent<double>(0.5, 1.0, 0.0, 0.7), 0.5);  // wide slab: the disk
}

TEST(AasSlab, ExtentGrowsWithAngleAndHalfWidth) {
  double prev_theta = 0.0;
  for (int i = 0; i <= 90; ++i) {
    const double th = std::numbers::pi / 2 * i / 90;
    const double e = shading::slab_extent<double>(0.5, std::cos(th), std::sin(th), 0.1);
    EXPECT_GE(e, prev_theta - 1e-12);
    prev_theta = e;
  }
  double prev_h = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double e = shading::slab_extent<double>(0.5, std::cos(0.4), std::sin(0.4), 0.01 * i);
    EXPECT_GE(e, prev_h - 1e-12);
    prev_h = e;
  }
}

}  // namespace
}  // namespace blursim::shading
