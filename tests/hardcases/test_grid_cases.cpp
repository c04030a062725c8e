// The hard cases of MODEL.md §5 at the level of one primitive: aas_setup in float, double and
// counting float, and its AasGrid, through every check of hard_checks.hpp, plus what each case
// implies by hand (d = 1 exactly without blur, d∥ = d_max for huge motion, and so on).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <string>

#include "hard_cases.hpp"
#include "hard_checks.hpp"

namespace blursim::hard {
namespace {

// Every check, with more perturbation pairs and rotation angles than the sweep affords.
Findings run_all(const std::vector<HardCase>& cases, std::uint64_t seed) {
  Findings F;
  CheckOptions opt;
  opt.continuity_pairs = 12;
  opt.angles = {0.3, 1.1, kPi / 2, 2.5, kPi, -0.77};
  for (std::size_t i = 0; i < cases.size(); ++i) check_case(cases[i], seed + 101 * i, opt, F);
  return F;
}

#define EXPECT_ALL_CHECKS(cases)                 \
  do {                                           \
    const Findings F = run_all(cases, __LINE__); \
    EXPECT_TRUE(F.ok()) << F.summary();          \
  } while (0)

void expect_unit(const HardCase& c, const char* what) {
  const Setups s = run_setups(c);
  for (const shading::AasSetupT<float>& f : {s.f, s.counted, shading::to_float(s.d)}) {
    EXPECT_EQ(f.d_par, 1.0f) << what;
    EXPECT_EQ(f.d_perp, 1.0f) << what;
    EXPECT_EQ(f.e_par_x, 1.0f) << what;
    EXPECT_EQ(f.e_par_y, 0.0f) << what;
    EXPECT_FALSE(f.anisotropic) << what;
  }
}

TEST(HardGrid, ZeroMotionAndZeroCoc) {
  const auto cases = cases_zero_blur(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) expect_unit(c, describe(c).c_str());
}

TEST(HardGrid, SpeedTowardsZero) {
  const auto cases = cases_speed_tiny(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) expect_unit(c, describe(c).c_str());
}

TEST(HardGrid, SpeedTowardsInfinity) {
  const auto cases = cases_speed_huge(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    EXPECT_EQ(s.f.d_par, c.params.max_spacing) << describe(c);
    EXPECT_EQ(s.d.d_par, double(c.params.max_spacing)) << describe(c);
    EXPECT_EQ(s.f.d_perp, 1.0f) << describe(c);
  }
}

TEST(HardGrid, CocTowardsZero) {
  const auto cases = cases_coc_tiny(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) expect_unit(c, describe(c).c_str());
}

TEST(HardGrid, CocLargerThanTheScreen) {
  const auto cases = cases_coc_huge(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    EXPECT_EQ(s.f.d_par, c.params.max_spacing) << describe(c);
    EXPECT_EQ(s.f.d_perp, c.params.max_spacing) << describe(c);
    EXPECT_EQ(s.d.d_perp, double(c.params.max_spacing)) << describe(c);
  }
}

TEST(HardGrid, StraddlingTheFocalPlane) {
  const auto cases = cases_straddle(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    EXPECT_EQ(s.f.phi_min, 0.0f) << describe(c);
    EXPECT_EQ(s.d.phi_min, 0.0) << describe(c);
    EXPECT_EQ(s.f.d_perp, 1.0f) << describe(c);
  }
}

TEST(HardGrid, OppositeVertexMotions) {
  const auto cases = cases_opposite_motions(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    // No motion reduction. The hull contains 0 in its interior for rotations and zooms about
    // the centroid; for opposite translations it is a segment through 0, which the rounded
    // float motions may miss by 1e-6 px (then s_min ≈ 0 and the reduction is nil all the same).
    const Setups s = run_setups(c);
    const Oracle o = oracle(c);
    const bool segment = o.mu[0] == -o.mu[1];
    if (!segment) {
      EXPECT_TRUE(s.f.isotropic_fallback) << describe(c);
      EXPECT_TRUE(s.d.isotropic_fallback) << describe(c);
    }
    EXPECT_EQ(s.f.d_par, s.f.d_perp) << describe(c);
    if (c.cam.coc_scale == 0.0) {
      EXPECT_EQ(s.f.d_par, 1.0f) << describe(c);
    }
  }
}

TEST(HardGrid, MotionParallelAndPerpendicularToAnEdge) {
  const auto cases = cases_edge_aligned(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    // Equal depths: every vertex moves by μ, so e∥ = μ/|μ| and d∥ = 0.5·|μ|/f_S (clamped).
    const Setups s = run_setups(c);
    const glm::dvec2 mu = c.screen.mu[0];
    const double speed = std::hypot(mu.x, mu.y);
    EXPECT_LT(angle_mod_pi({s.f.e_par_x, s.f.e_par_y}, mu), 1e-5) << describe(c);
    EXPECT_NEAR(s.d.d_par, std::min(0.5 * speed / c.params.f_shutter, 8.0), 1e-4) << describe(c);
    EXPECT_EQ(s.f.d_perp, 1.0f) << describe(c);
  }
}

TEST(HardGrid, CoincidentVertices) {
  EXPECT_ALL_CHECKS(cases_coincident(grid_camera()));
}

TEST(HardGrid, Slivers) {
  EXPECT_ALL_CHECKS(cases_slivers(grid_camera()));
}

TEST(HardGrid, VertexBehindTheCameraAtShutterOpenOnly) {
  const auto cases = cases_behind_at_open(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    EXPECT_TRUE(s.f.motion_fallback) << describe(c);
    EXPECT_TRUE(s.d.motion_fallback) << describe(c);
    EXPECT_EQ(s.f.d_par, s.f.d_perp) << describe(c);  // no motion reduction: ρ on both axes
  }
}

TEST(HardGrid, VertexExactlyAtWZero) {
  const auto cases = cases_w_zero(grid_camera());
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    if (build(c).prim.moves) {
      EXPECT_TRUE(s.f.motion_fallback) << describe(c);
    }
    EXPECT_EQ(s.f.d_par, s.f.d_perp) << describe(c);
  }
}

TEST(HardGrid, CoordinatesNearTheFloatLimits) {
  EXPECT_ALL_CHECKS(cases_float_limits(grid_camera()));
}

TEST(HardGrid, Denormals) {
  EXPECT_ALL_CHECKS(cases_denormals(grid_camera()));
}

// The inputs an earlier sweep found the float bugs with (see cases_found_by_the_sweep).
TEST(HardGrid, RegressionsFoundByTheSweep) {
  const auto cases = cases_found_by_the_sweep();
  EXPECT_ALL_CHECKS(cases);
  for (const auto& c : cases) {
    const Setups s = run_setups(c);
    EXPECT_FALSE(s.f.isotropic_fallback) << describe(c);
    EXPECT_GT(s.f.d_par, 2.0f) << describe(c);
  }
}

}  // namespace
}  // namespace blursim::hard
