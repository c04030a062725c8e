// The AAS grid's mapping (MODEL.md §4): cells of d∥ × d⊥ in the frame (e∥, e⊥) from the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "aas_fixture.hpp"
#include "models/shading/aas_grid.hpp"

namespace blursim::shading {
namespace {

shading::AasSetupT<float> frame(float angle, float d_par, float d_perp, float o_par, float o_perp) {
  shading::AasSetupT<float> s;
  s.e_par_x = std::cos(angle);
  s.e_par_y = std::sin(angle);
  s.d_par = d_par;
  s.d_perp = d_perp;
  s.origin_par = o_par;
  s.origin_perp = o_perp;
  return s;
}

TEST(AasGrid, CellCentreMapsBackToItsCell) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> ang(-3.14f, 3.14f), d(1.0f, 16.0f);
  std::uniform_int_distribution<int> c(-50, 400);
  for (int trial = 0; trial < 1000; ++trial) {
    const shading::AasGrid g(frame(ang(rng), d(rng), d(rng), -20.0f, 35.0f));
    const shading::Cell cell{c(rng), c(rng)};
    const shading::Cell back = g.cell_of(g.cell_center(cell));
    EXPECT_EQ(back.x, cell.x);
    EXPECT_EQ(back.y, cell.y);
  }
}

TEST(AasGrid, StepsOfOneSpacingAlongTheFrameMoveOneCell) {
  const float a = 0.6f;
  const shading::AasGrid g(frame(a, 6.0f, 2.0f, 0.0f, 0.0f));
  const glm::vec2 e{std::cos(a), std::sin(a)}, n{-std::sin(a), std::cos(a)};
  const glm::vec2 p = g.cell_center({10, 7});
  EXPECT_EQ(g.cell_of(p + 6.0f * e).x, 11);
  EXPECT_EQ(g.cell_of(p + 6.0f * e).y, 7);
  EXPECT_EQ(g.cell_of(p + 2.0f * n).y, 8);
  EXPECT_EQ(g.cell_of(p + 2.9f * e).x, 10);  // within the cell: less than half a spacing
}

TEST(AasGrid, SetupOriginPutsTheReferenceTriangleInNonNegativeCells) {
  const auto prim = testing::translating_triangle({40, 25});
  const auto s = shading::aas_setup<float>(prim, testing::test_camera(), testing::test_params());
  ASSERT_TRUE(s.anisotropic);
  const shading::AasGrid g(s);
  int min_x = 1 << 30, min_y = 1 << 30;
  for (const auto& v : prim.reference_screen) {
    const shading::Cell c = g.cell_of(v);
    min_x = std::min(min_x, c.x);
    min_y = std::min(min_y, c.y);
  }
  // The bounding-box corner is the origin: the lowest cells are 0 (−1 only by rounding).
  EXPECT_GE(min_x, -1);
  EXPECT_LE(min_x, 0);
  EXPECT_GE(min_y, -1);
  EXPECT_LE(min_y, 0);
}

TEST(AasGrid, CellAreaIsTheProductOfTheSpacings) {
  // Count the cells hit by a dense lattice of points in a 200×200 px square: about area/(d∥·d⊥).
  const shading::AasGrid g(frame(0.3f, 5.0f, 2.0f, 0.0f, 0.0f));
  std::set<std::pair<int, int>> cells;
  for (int y = 0; y < 800; ++y)
    for (int x = 0; x < 800; ++x) {
      const shading::Cell c =
          g.cell_of({0.25f * static_cast<float>(x), 0.25f * static_cast<float>(y)});
      cells.insert({c.x, c.y});
    }
  const double expected = 200.0 * 200.0 / 10.0;
  EXPECT_NEAR(static_cast<double>(cells.size()), expected, 0.1 * expected);
}

}  // namespace
}  // namespace blursim::shading
