// AAS with its bounds per sub-triangle (shading.mode aas_split, MODEL.md §5.6): how a primitive is
// cut, each sub-triangle's setup against a brute-force double-precision one, and the stored cells.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <glm/geometric.hpp>

#include "aas_fixture.hpp"
#include "models/shading/shading_grid_registry.hpp"

namespace blursim::shading {
namespace {

constexpr float kSplitPx = 32.0f;
constexpr float kW = 5.0f;  // every vertex at one depth: screen motion is affine over the triangle

GridFrameSettings settings() {
  GridFrameSettings s;
  s.viewport = {testing::kWidth, testing::kHeight};
  s.aas_max_spacing = 8.0f;
  s.aas_split_px = kSplitPx;
  return s;
}

std::unique_ptr<GridBuilder> builder(const char* mode) {
  const auto* entry = ShadingGridRegistry::find(mode);
  EXPECT_NE(entry, nullptr);
  return entry->factory(settings());
}

// A triangle with screen vertices s at shutter open and s + mu at close.
geometry::Triangle5D triangle(std::array<glm::vec2, 3> s, std::array<glm::vec2, 3> mu) {
  geometry::Triangle5D t;
  for (std::size_t i = 0; i < 3; ++i) {
    t.open[i] = testing::clip_of(s[i], kW);
    t.close[i] = testing::clip_of(s[i] + mu[i], kW);
  }
  t.moves = true;
  return t;
}

// A dolly over a floor: motion grows with the distance from the focus of expansion (640, 200).
std::array<glm::vec2, 3> dolly(std::array<glm::vec2, 3> s, float k) {
  const glm::vec2 foe{640.0f, 200.0f};
  return {k * (s[0] - foe), k * (s[1] - foe), k * (s[2] - foe)};
}

// About 700 px a side, at the shutter's middle 1.25 times that (the dolly's reference): cut
// into fewer than 32 sub-triangles per edge.
const std::array<glm::vec2, 3> kBig = {glm::vec2{200, 650}, glm::vec2{900, 640},
                                       glm::vec2{600, 300}};

TEST(AasSplit, SmallPrimitivesAreSetUpAsInAas) {
  const std::array<glm::vec2, 3> s = {glm::vec2{600, 300}, glm::vec2{625, 305},
                                      glm::vec2{610, 320}};
  const auto tri = triangle(s, dolly(s, 0.4f));
  const ReferenceTriangle ref(tri, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
  auto aas = builder("aas"), split = builder("aas_split");
  GridSetupReport ra, rs;
  const ShadingGrid& ga = aas->grid_for(tri, &ref, {}, ra);
  const ShadingGrid& gs = split->grid_for(tri, &ref, {}, rs);
  EXPECT_EQ(rs.setups, 1u);
  EXPECT_EQ(rs.ops, ra.ops);
  EXPECT_EQ(rs.d_par(), ra.d_par());
  EXPECT_GT(ra.d_par(), 1.0f);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int k = 0; k < 500; ++k) {
    const float a = u(rng), b = u(rng) * (1.0f - a);
    const glm::vec2 x = ref.screen_vertices()[0] +
                        a * (ref.screen_vertices()[1] - ref.screen_vertices()[0]) +
                        b * (ref.screen_vertices()[2] - ref.screen_vertices()[0]);
    EXPECT_EQ(gs.cell_of(x).x, ga.cell_of(x).x);
    EXPECT_EQ(gs.cell_of(x).y, ga.cell_of(x).y);
  }
}

// Each sub-triangle's setup is the AAS setup of the surface between its corners: against double
// precision on corners and motions found independently (the motion field of a dolly is affine).
TEST(AasSplit, EverySubTriangleHasTheSetupOfItsOwnCornersAndMotions) {
  const auto tri = triangle(kBig, dolly(kBig, 0.5f));
  const ReferenceTriangle ref(tri, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
  auto split = builder("aas_split");
  GridSetupReport report;
  (void)split->grid_for(tri, &ref, {}, report);
  const std::array<glm::vec2, 3>& r = ref.screen_vertices();
  double longest = 0.0;
  for (std::size_t k = 0; k < 3; ++k)
    longest = std::max(longest, static_cast<double>(glm::distance(r[k], r[(k + 1) % 3])));
  const int n = static_cast<int>(std::ceil(longest / kSplitPx));
  ASSERT_GT(n, 1);
  ASSERT_LT(n, 32);
  EXPECT_EQ(report.setups, static_cast<std::uint32_t>(n * n + 1));  // the cut's and the whole's

  const AasCamera cam = aas_camera(settings());
  const AasParams params = aas_params(settings());
  const AasSetupT<double> whole = aas_setup<double>(
      testing::moving_triangle(kBig, dolly(kBig, 0.5f), {kW, kW, kW}, {kW, kW, kW}), cam, params);
  double d_par_sum = 0.0, d_perp_sum = 0.0;
  int finer_than_whole = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + j < n; ++i)
      for (int upper = 0; upper < (i + j < n - 1 ? 2 : 1); ++upper) {
        const std::array<glm::ivec2, 3> c =
            upper ? std::array<glm::ivec2, 3>{{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}}
                  : std::array<glm::ivec2, 3>{{{i, j}, {i + 1, j}, {i, j + 1}}};
        std::array<glm::vec2, 3> open{}, mu{};
        for (std::size_t k = 0; k < 3; ++k) {
          const double b1 = c[k].x / double(n), b2 = c[k].y / double(n);
          const glm::dvec2 p = glm::dvec2(kBig[0]) + b1 * glm::dvec2(kBig[1] - kBig[0]) +
                               b2 * glm::dvec2(kBig[2] - kBig[0]);
          open[k] = glm::vec2(p);
          mu[k] = 0.5f * (glm::vec2(p) - glm::vec2{640.0f, 200.0f});
        }
        const AasSetupT<double> sub = aas_setup<double>(
            testing::moving_triangle(open, mu, {kW, kW, kW}, {kW, kW, kW}), cam, params);
        d_par_sum += sub.d_par;
        d_perp_sum += sub.d_perp;
        // A sub-triangle's motions are a part of the whole's: its bound is never finer.
        EXPECT_GE(sub.d_par, whole.d_par - 1e-9);
        if (sub.d_par > whole.d_par + 0.5) ++finer_than_whole;
      }
  EXPECT_NEAR(report.d_par_sum, d_par_sum, 1e-3 * n * n);
  EXPECT_NEAR(report.d_perp_sum, d_perp_sum, 1e-3 * n * n);
  // The dolly's slowest motion is near the focus of expansion, far from most of the triangle.
  EXPECT_GT(finer_than_whole, n * n / 2);
}

TEST(AasSplit, CellsNameTheirSubTriangleAndMapBack) {
  const auto tri = triangle(kBig, dolly(kBig, 0.5f));
  const ReferenceTriangle ref(tri, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
  auto split = builder("aas_split");
  GridSetupReport report;
  const ShadingGrid& g = split->grid_for(tri, &ref, {}, report);
  const int n = static_cast<int>(std::lround(std::sqrt(report.setups)));
  std::map<std::pair<int, int>, int> quad_owner;  // quad → sub-triangle
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 20000; ++k) {
    const double b1 = u(rng), b2 = u(rng);
    if (b1 + b2 >= 1.0) continue;
    // Away from the sub-triangles' edges, whose side is a matter of rounding.
    const double f1 = b1 * n - std::floor(b1 * n), f2 = b2 * n - std::floor(b2 * n);
    if (std::min({f1, f2, 1.0 - f1, 1.0 - f2, std::fabs(f1 + f2 - 1.0)}) < 1e-3) continue;
    const int sub =
        2 * (static_cast<int>(b2 * n) * n + static_cast<int>(b1 * n)) + (f1 + f2 >= 1.0 ? 1 : 0);
    const std::array<glm::vec2, 3>& r = ref.screen_vertices();
    const glm::vec2 x =
        glm::vec2(glm::dvec2(r[0]) + b1 * glm::dvec2(r[1] - r[0]) + b2 * glm::dvec2(r[2] - r[0]));
    const Cell c = g.cell_of(x);
    // The cell's centre is within a cell of d ≤ 8 px of x; inside x's sub-triangle it is in the
    // same cell (outside, it belongs to a neighbour's grid).
    const glm::vec2 centre = g.cell_center(c);
    EXPECT_LE(glm::distance(centre, x), 0.5f * std::sqrt(2.0f) * 8.0f + 1e-3f);
    const glm::dvec2 e1 = glm::dvec2(r[1] - r[0]), e2 = glm::dvec2(r[2] - r[0]);
    const glm::dvec2 d = glm::dvec2(centre) - glm::dvec2(r[0]);
    const double det = e1.x * e2.y - e1.y * e2.x;
    const double c1 = (d.x * e2.y - d.y * e2.x) / det * n, c2 = (e1.x * d.y - e1.y * d.x) / det * n;
    const double g1 = c1 - std::floor(c1), g2 = c2 - std::floor(c2);
    const bool same = std::floor(c1) == std::floor(b1 * n) &&
                      std::floor(c2) == std::floor(b2 * n) &&
                      (g1 + g2 >= 1.0) == (f1 + f2 >= 1.0) &&
                      std::min({g1, g2, 1.0 - g1, 1.0 - g2, std::fabs(g1 + g2 - 1.0)}) > 1e-3;
    if (same) {
      const Cell back = g.cell_of(centre);
      EXPECT_EQ(back.x, c.x);
      EXPECT_EQ(back.y, c.y);
      ++checked;
    }
    const auto [it, inserted] =
        quad_owner.emplace(std::pair{floor_half(c.x), floor_half(c.y)}, sub);
    EXPECT_EQ(it->second, sub) << "a quad shared by two sub-triangles";
  }
  EXPECT_GT(checked, 5000);
  EXPECT_GT(quad_owner.size(), 1000u);
}

// A translation moves every sub-triangle as the whole: the same grid everywhere, and the cut
// would only add quads at its edges, so the whole primitive's grid is kept (its setups counted).
TEST(AasSplit, ATranslationKeepsTheWholePrimitivesGrid) {
  const std::array<glm::vec2, 3> mu = {glm::vec2{60, 20}, glm::vec2{60, 20}, glm::vec2{60, 20}};
  const auto tri = triangle(kBig, mu);
  const ReferenceTriangle ref(tri, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
  auto aas = builder("aas"), split = builder("aas_split");
  GridSetupReport ra, rs;
  const ShadingGrid& ga = aas->grid_for(tri, &ref, {}, ra);
  const ShadingGrid& gs = split->grid_for(tri, &ref, {}, rs);
  EXPECT_GT(rs.setups, 100u);
  EXPECT_GT(rs.ops, 50 * ra.ops);
  EXPECT_EQ(rs.d_par(), ra.d_par());
  const std::array<glm::vec2, 3>& r = ref.screen_vertices();
  for (const float a : {0.1f, 0.3f, 0.5f})
    for (const float b : {0.1f, 0.2f, 0.4f}) {
      const glm::vec2 x = r[0] + a * (r[1] - r[0]) + b * (r[2] - r[0]);
      EXPECT_EQ(gs.cell_of(x).x, ga.cell_of(x).x);
      EXPECT_EQ(gs.cell_of(x).y, ga.cell_of(x).y);
    }
}

TEST(AasSplit, HugeOrDegeneratePrimitivesAreNotSplit) {
  auto split = builder("aas_split");
  GridSetupReport report;
  // Collinear (no screen barycentrics to cut by), below half a square pixel, or longer than
  // 1e8 px (its sub-triangles' cells would not fit): not considered for a cut, one setup.
  const std::array<glm::vec2, 3> line = {glm::vec2{0, 360}, glm::vec2{500, 360},
                                         glm::vec2{1000, 360}};
  const std::array<glm::vec2, 3> sliver = {glm::vec2{0, 360}, glm::vec2{1000, 360},
                                           glm::vec2{500, 360.0005f}};
  const std::array<glm::vec2, 3> far = {glm::vec2{-3e8f, 0}, glm::vec2{3e8f, 10},
                                        glm::vec2{0, 3e8f}};
  for (const auto& s : {line, sliver, far}) {
    const auto tri = triangle(s, {glm::vec2{40, 0}, glm::vec2{40, 0}, glm::vec2{40, 0}});
    const ReferenceTriangle ref(tri, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
    (void)split->grid_for(tri, &ref, {}, report);
    EXPECT_EQ(report.setups, 1u);
  }
  // Long but representable: at most 32 sub-triangles per edge.
  const std::array<glm::vec2, 3> wide = {glm::vec2{-5e4f, 0}, glm::vec2{5e4f, 10},
                                         glm::vec2{0, 5e4f}};
  const auto big = triangle(wide, dolly(wide, 0.01f));
  const ReferenceTriangle big_ref(big, 0.5f, 0.1f, {testing::kWidth, testing::kHeight});
  const ShadingGrid& g = split->grid_for(big, &big_ref, {}, report);
  EXPECT_EQ(report.setups, 32u * 32u + 1u);
  const Cell c = g.cell_of({0.0f, 100.0f});
  const glm::vec2 centre = g.cell_center(c);
  EXPECT_LE(glm::distance(centre, glm::vec2{0.0f, 100.0f}), 6.0f);
}

}  // namespace
}  // namespace blursim::shading
