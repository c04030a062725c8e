// Properties of MODEL.md §5's formulas themselves (not of their implementation) that the
// stability suite found, each on an explicit input with its values, so that a change of the
// model shows here. The checks of hard_checks.hpp allow for exactly these and nothing more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hard_cases.hpp"
#include "hard_checks.hpp"

namespace blursim::hard {
namespace {

// e∥ is the direction of the hull point nearest to 0, and Δ the cone half-angle around it. Where
// that point switches from a vertex to the interior of an edge (the edge perpendicular to the
// ray to the vertex), it moves by √(ε·s), not ε, under a perturbation ε of the motions: e∥, Δ
// and d∥ are Hölder-½ there, not Lipschitz. Motions (100, 0), (100, 1), (150, −60) px, f_S = 3:
// moving the second one by −1e-4 relative in x (0.01 px) turns e∥ by 0.01 rad, 100 times the
// 1e-4 rad a Lipschitz direction would, and changes d∥ by about 2 %.
TEST(ModelSection5, MotionDirectionIsOnlyHolderContinuousAtAVertexEdgeSwitch) {
  const HardCamera cam = grid_camera();
  const auto t = base_triangle(cam);
  const std::array<double, 3> w{5.0, 5.0, 5.0};
  auto with_b = [&](double bx) {
    return from_screen(cam, t, {glm::dvec2{100, 0}, glm::dvec2{bx, 1}, glm::dvec2{150, -60}}, w, w);
  };
  const shading::AasSetupT<double> a = double_setup(with_b(100.0)), b = double_setup(with_b(99.99));
  const double turn = angle_mod_pi({a.e_par_x, a.e_par_y}, {b.e_par_x, b.e_par_y});
  const double change = std::abs(std::log(b.d_par / a.d_par));
  std::printf("d_par %.6f -> %.6f (%.2f %%), e_par turns %.4f rad, s_min %.4f -> %.4f\n", a.d_par,
              b.d_par, 100 * change, turn, a.s_min, b.s_min);
  EXPECT_GT(turn, 50 * 1e-4);            // far beyond a Lipschitz turn of the order of ε/s = 1e-4
  EXPECT_LT(turn, 0.02);                 // and within √(ε/s)-type bounds (direction_modulus)
  EXPECT_GT(change, 50 * 2e-4);          // d∥ moves by percent for a 1e-4 input change
  EXPECT_NEAR(b.s_min, a.s_min, 0.011);  // s_min itself stays 1-Lipschitz
  // The continuity check allows exactly this (its direction modulus is Hölder-½).
  Findings F;
  check_continuity_pair(with_b(100.0), with_b(99.99), 1e-4, F);
  EXPECT_TRUE(F.ok()) << F.summary();
  // The other way the nearest point stays at the vertex: nothing moves.
  const shading::AasSetupT<double> c = double_setup(with_b(100.01));
  EXPECT_NEAR(c.d_par, a.d_par, 1e-6 * a.d_par);
}

// A vertex at or behind the near plane at a shutter end switches the motion reduction off
// (§5: "no usable motion"). A triangle translating by 32 px has d∥ = 0.5·32/f_S ≈ 5.3 px with
// that vertex at w = near·(1 + 1e-6) at shutter open, and d∥ = d⊥ = 1 px at near·(1 − 1e-6): a
// jump, and a finer grid for a primitive moved closer to the camera (no less motion blur, more
// defocus).
TEST(ModelSection5, MotionFallbackAtTheNearPlaneIsAJumpToAFinerGrid) {
  const HardCamera cam = with_lens(grid_camera(), 10.0, 10.0);
  auto with_w0 = [&](double w0) {
    const std::array<glm::dvec4, 3> open{clip(-0.3, 0.2, w0), clip(0.2, 0.25, 5), clip(0, -0.3, 5)};
    const std::array<glm::dvec4, 3> close{clip(-0.25, 0.2, 5), clip(0.25, 0.25, 5),
                                          clip(0.05, -0.3, 5)};
    return from_clip(cam, open, close);
  };
  const shading::AasSetupT<double> in_front = double_setup(with_w0(cam.near * (1 + 1e-6)));
  const shading::AasSetupT<double> behind = double_setup(with_w0(cam.near * (1 - 1e-6)));
  std::printf("w0 = near·(1 ± 1e-6): d_par %.3f -> %.3f, d_perp %.3f -> %.3f\n", in_front.d_par,
              behind.d_par, in_front.d_perp, behind.d_perp);
  EXPECT_FALSE(in_front.motion_fallback);
  EXPECT_TRUE(behind.motion_fallback);
  EXPECT_NEAR(in_front.d_par, 0.5 * 32.0 / 3.0, 1e-3);
  EXPECT_EQ(behind.d_par, 1.0);
  EXPECT_NEAR(behind.d_perp, in_front.d_perp, 1e-9);  // the CoC side is continuous
}

}  // namespace
}  // namespace blursim::hard
