// Coarse pixel shading's rate (cps_rate.hpp, MODEL.md §5.7) against a brute force over the
// rates in double: a rate fits iff its Nyquist box, widened by the tolerance, contains the four
// corners of AAS's passband; the rate is the fitting one of the largest cell. And the screen
// grid of w × h px against floor division.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "aas_fixture.hpp"
#include "models/common/counted_float.hpp"
#include "models/shading/cps_rate.hpp"
#include "models/shading/shading_grid.hpp"

namespace blursim::shading {
namespace {

using testing::setup;

// How far inside (> 0) or outside (< 0) its limit the rate's worst axis is, relative: the
// margins of the brute force, so that a sample on a boundary (where float and double may
// round apart) can be told from a disagreement. An axis at 1 px always fits: nothing finer
// than the pixel rate exists.
double margin(const AasSetupT<float>& s, const CpsRate& r) {
  const double ex = s.e_par_x, ey = s.e_par_y;
  const double px = -ey, py = ex;  // e⊥
  const double a = 0.5 / s.d_par, b = 0.5 / s.d_perp;
  double worst = 1e300;
  for (int i = -1; i <= 1; i += 2)
    for (int j = -1; j <= 1; j += 2) {
      const double wx = i * a * ex + j * b * px, wy = i * a * ey + j * b * py;
      const double lim_x = kCpsFitTolerance * 0.5 / r.w, lim_y = kCpsFitTolerance * 0.5 / r.h;
      if (r.w > 1) worst = std::min(worst, (lim_x - std::fabs(wx)) / lim_x);
      if (r.h > 1) worst = std::min(worst, (lim_y - std::fabs(wy)) / lim_y);
    }
  return worst;
}

int brute_force(const AasSetupT<float>& s, double* closest) {
  int best = 0;
  *closest = 1e300;
  for (std::size_t i = 0; i < kCpsRates.size(); ++i) {
    const double m = margin(s, kCpsRates[i]);
    if (i > 0) *closest = std::min(*closest, std::fabs(m));
    if (m >= 0 && kCpsRates[i].w * kCpsRates[i].h > kCpsRates[static_cast<std::size_t>(best)].w *
                                                        kCpsRates[static_cast<std::size_t>(best)].h)
      best = static_cast<int>(i);
  }
  return best;
}

TEST(CpsRate, MatchesTheBruteForceOverTheRates) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<float> angle(-3.2f, 3.2f), d(1.0f, 10.0f);
  int compared = 0, by_rate[7] = {};
  for (int k = 0; k < 200000; ++k) {
    // Every eighth on an axis or a diagonal, where the rule's cases meet.
    const float a = k % 8 == 0 ? static_cast<float>(k % 5) * 0.7853982f : angle(rng);
    const AasSetupT<float> s = setup(a, d(rng), d(rng));
    double closest = 0;
    const int want = brute_force(s, &closest);
    if (closest < 1e-5) continue;  // on a boundary: float and double may round apart
    ++compared;
    ++by_rate[want];
    ASSERT_EQ(cps_rate_index(s), want)
        << "angle " << a << " d_par " << s.d_par << " d_perp " << s.d_perp;
  }
  EXPECT_GT(compared, 190000);
  for (int r = 0; r < 7; ++r) EXPECT_GT(by_rate[r], 100) << kCpsRates[r].name;
}

TEST(CpsRate, NoBlurIsThePixelRate) {
  EXPECT_EQ(cps_rate_index(AasSetupT<float>{}), 0);
  for (float a : {0.0f, 0.3f, 1.0f, 2.0f}) EXPECT_EQ(cps_rate_index(setup(a, 1.0f, 1.0f)), 0);
}

TEST(CpsRate, AlongAnAxisTheSpacingsAreTheLimits) {
  AasSetupT<float> s = setup(0.0f, 2.0f, 1.0f);
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(s))].name, "2x1");
  s.e_par_y = 1e-7f;  // float rounding of a motion along x: still an exact fit
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(s))].name, "2x1");
  s.d_par = 1.97f;  // a little short of 2 px: not enough
  EXPECT_EQ(cps_rate_index(s), 0);
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(setup(0.0f, 8.0f, 8.0f)))].name,
            "4x4");
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(setup(0.0f, 8.0f, 2.0f)))].name,
            "4x2");
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(setup(0.0f, 5.0f, 1.0f)))].name,
            "2x1");  // no 4x1 in the set
}

TEST(CpsRate, AQuarterTurnSwapsTheRate) {
  for (float d_par : {1.5f, 2.0f, 3.0f, 4.0f, 8.0f})
    for (float d_perp : {1.0f, 2.0f, 4.5f}) {
      AasSetupT<float> s = setup(0.0f, d_par, d_perp), t = s;
      t.e_par_x = 0.0f;
      t.e_par_y = 1.0f;
      const CpsRate& a = kCpsRates[static_cast<std::size_t>(cps_rate_index(s))];
      const CpsRate& b = kCpsRates[static_cast<std::size_t>(cps_rate_index(t))];
      EXPECT_EQ(a.w, b.h) << d_par << ' ' << d_perp;
      EXPECT_EQ(a.h, b.w) << d_par << ' ' << d_perp;
    }
}

TEST(CpsRate, ADiagonalStreakGetsLessThanOneAlongAnAxis) {
  // At 45°, d∥ = 8, d⊥ = 1: W = H = √2/(1/8 + 1) ≈ 1.26 px, so the pixel rate.
  EXPECT_EQ(cps_rate_index(setup(0.7853982f, 8.0f, 1.0f)), 0);
  // d∥ = d⊥ = 3 at 45° (isotropic, though AAS would keep such a grid on the axes): W = 2.12.
  EXPECT_EQ(kCpsRates[static_cast<std::size_t>(cps_rate_index(setup(0.7853982f, 3.0f, 3.0f)))].name,
            "2x2");
}

TEST(CpsRate, NotANumberIsThePixelRate) {
  AasSetupT<float> s = setup(0.0f, 4.0f, 4.0f);
  s.e_par_x = std::nanf("");
  EXPECT_EQ(cps_rate_index(s), 0);
}

TEST(CpsRate, CountedTheSameAndCheap) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> angle(-3.2f, 3.2f), d(1.0f, 10.0f);
  for (int k = 0; k < 1000; ++k) {
    const AasSetupT<float> s = setup(angle(rng), d(rng), d(rng));
    AasSetupT<CountedFloat> c;
    c.e_par_x = s.e_par_x;
    c.e_par_y = s.e_par_y;
    c.d_par = s.d_par;
    c.d_perp = s.d_perp;
    const std::uint64_t before = counted_float_ops();
    EXPECT_EQ(cps_rate_index(c), cps_rate_index(s));
    const std::uint64_t ops = counted_float_ops() - before;
    EXPECT_GE(ops, 12u);  // 2 |·|, 2 ÷, 4 ×, 2 +, and at least one comparison per axis
    EXPECT_LE(ops, 14u);
  }
}

TEST(CpsGrid, CellsAreFloorDivisionAndCentresTheirMiddles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> pos(-300.0f, 300.0f);
  for (const CpsRate& r : kCpsRates) {
    const DsGrid grid(static_cast<float>(r.w), static_cast<float>(r.h));
    for (int k = 0; k < 20000; ++k) {
      const glm::vec2 x{pos(rng), pos(rng)};
      const Cell c = grid.cell_of(x);
      EXPECT_EQ(c.x, static_cast<std::int32_t>(std::floor(double(x.x) / r.w))) << r.name;
      EXPECT_EQ(c.y, static_cast<std::int32_t>(std::floor(double(x.y) / r.h))) << r.name;
      const glm::vec2 m = grid.cell_center(c);
      EXPECT_EQ(double(m.x), (c.x + 0.5) * r.w) << r.name;
      EXPECT_EQ(double(m.y), (c.y + 0.5) * r.h) << r.name;
    }
  }
  // The square constructor is DS's grid, unchanged.
  const DsGrid square(1.0f), pair(1.0f, 1.0f);
  for (float v : {-2.5f, -0.0f, 0.49f, 7.99f})
    EXPECT_EQ(square.cell_of({v, v}).x, pair.cell_of({v, v}).x);
}

}  // namespace
}  // namespace blursim::shading
