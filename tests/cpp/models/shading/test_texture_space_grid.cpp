// The texture-space grid (shading.mode texture_space, MODEL.md §5.8) against brute force in
// double precision: the band (box ∩ slabs, by sampling), the texel coordinates and levels at a
// point (perspective-correct interpolation from the vertices' depths, the Jacobian by finite
// differences, the support function from the vertices of the linear programme), the cells and their
// centres, the alias-free property and its maximality, and the relation to DS.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "aas_fixture.hpp"
#include "models/shading/texture_space_grid.hpp"

namespace blursim::shading {
namespace {

const geometry::Viewport kViewport{testing::kWidth, testing::kHeight};

using testing::setup;

bool in_band_brute(double x, double y, const AasSetupT<float>& s) {
  const double a = x * s.e_par_x + y * s.e_par_y, b = -x * s.e_par_y + y * s.e_par_x;
  return std::fabs(x) <= 0.5 && std::fabs(y) <= 0.5 && std::fabs(a) <= 0.5 / s.d_par &&
         std::fabs(b) <= 0.5 / s.d_perp;
}

bool in_polygon(double x, double y, const TexelBand<float>& b) {
  // Convex, either orientation: every edge's cross product has one sign.
  int sign = 0;
  for (int i = 0; i < b.n; ++i) {
    const int j = (i + 1) % b.n;
    const double c = (static_cast<double>(b.x[j]) - b.x[i]) * (y - b.y[i]) -
                     (static_cast<double>(b.y[j]) - b.y[i]) * (x - b.x[i]);
    const int s = c > 0 ? 1 : (c < 0 ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

// The band's support function h(c) = max |ω·c| over ω in box ∩ slabs: a linear programme, whose
// optimum is a vertex, so the largest over every feasible crossing of two of its 8 boundary
// lines (n·ω = h).
double support_brute(double cx, double cy, const AasSetupT<float>& s) {
  const double ex = s.e_par_x, ey = s.e_par_y;
  const std::array<std::array<double, 3>, 8> lines = {{{1, 0, 0.5},
                                                       {-1, 0, 0.5},
                                                       {0, 1, 0.5},
                                                       {0, -1, 0.5},
                                                       {ex, ey, 0.5 / s.d_par},
                                                       {-ex, -ey, 0.5 / s.d_par},
                                                       {-ey, ex, 0.5 / s.d_perp},
                                                       {ey, -ex, 0.5 / s.d_perp}}};
  double h = 0.0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const auto& a = lines[i];
      const auto& b = lines[j];
      const double det = a[0] * b[1] - a[1] * b[0];
      if (std::fabs(det) < 1e-12) continue;
      const double x = (a[2] * b[1] - a[1] * b[2]) / det, y = (a[0] * b[2] - a[2] * b[0]) / det;
      bool feasible = true;
      for (const auto& l : lines) feasible = feasible && l[0] * x + l[1] * y <= l[2] + 1e-12;
      if (feasible) h = std::max(h, std::fabs(x * cx + y * cy));
    }
  return h;
}

TEST(TextureSpaceBand, IsTheBoxCutByAasSlabs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), d(1.0f, 8.0f);
  std::uniform_real_distribution<double> w(-0.6, 0.6);
  for (int trial = 0; trial < 200; ++trial) {
    const AasSetupT<float> s = setup(angle(rng), d(rng), d(rng));
    const TexelBand<float> b = texel_band<float>(s);
    ASSERT_GE(b.n, 4);
    ASSERT_LE(b.n, 8);
    for (int k = 0; k < 400; ++k) {
      const double x = w(rng), y = w(rng);
      // Away from the boundary by more than float rounding of the polygon's vertices.
      bool near_edge = false;
      for (double dx : {-1e-5, 1e-5})
        for (double dy : {-1e-5, 1e-5})
          near_edge = near_edge || in_band_brute(x + dx, y + dy, s) != in_band_brute(x, y, s);
      if (near_edge) continue;
      EXPECT_EQ(in_polygon(x, y, b), in_band_brute(x, y, s)) << trial << ": " << x << ", " << y;
    }
  }
}

TEST(TextureSpaceBand, NoBlurIsThePixelBoxAndMoreBlurOnlyCutsIt) {
  // d = 1 slabs, turned, never cut the box's support along the axes.
  EXPECT_NEAR(support_brute(1, 0, setup(0.3f, 1.0f, 1.0f)), 0.5, 1e-9);
  EXPECT_NEAR(support_brute(0, 1, setup(0.3f, 1.0f, 1.0f)), 0.5, 1e-9);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<float> angle(0.0f, 6.2831853f), d(1.0f, 4.0f);
  std::uniform_real_distribution<double> c(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const float a = angle(rng), dp = d(rng), dq = d(rng);
    const TexelBand<float> less = texel_band<float>(setup(a, dp, dq));
    const TexelBand<float> more = texel_band<float>(setup(a, 2.0f * dp, dq));
    const double cx = c(rng), cy = c(rng);
    auto h = [&](const TexelBand<float>& b) {
      double m = 0.0;
      for (int i = 0; i < b.n; ++i) m = std::max(m, std::fabs(b.x[i] * cx + b.y[i] * cy));
      return m;
    };
    EXPECT_LE(h(more), h(less) + 1e-6);
    EXPECT_LE(h(less), 0.5 * (std::fabs(cx) + std::fabs(cy)) + 1e-6);  // the pixel box's
    EXPECT_NEAR(h(less), support_brute(cx, cy, setup(a, dp, dq)),
                1e-5 * (std::fabs(cx) + std::fabs(cy)));
  }
}

TEST(TextureSpaceParam, ScalesTextureCoordinatesOrFallsBackToBarycentrics) {
  const TexelParam t =
      texel_param({glm::vec2{0.0f, 0.0f}, {0.5f, 0.0f}, {0.0f, 0.25f}}, {256, 512});
  EXPECT_FALSE(t.barycentric);
  EXPECT_EQ(t.p[1], glm::vec2(128.0f, 0.0f));
  EXPECT_EQ(t.p[2], glm::vec2(0.0f, 128.0f));
  for (const auto& uv : {std::array<glm::vec2, 3>{},  // no texture coordinates
                         std::array<glm::vec2, 3>{glm::vec2{0, 0}, {1, 1}, {2, 2}},  // collinear
                         std::array<glm::vec2, 3>{glm::vec2{0, 0}, {1, 0}, {NAN, 1}}}) {
    const TexelParam b = texel_param(uv, {64, 64});
    EXPECT_TRUE(b.barycentric);
    EXPECT_EQ(b.p[1], glm::vec2(1.0f, 0.0f));
  }
}

// A triangle of screen vertices s at depths w (static), texel coordinates p.
struct Case {
  std::array<glm::vec2, 3> s;
  std::array<float, 3> w;
  std::array<glm::vec2, 3> p;
  AasSetupT<float> aas;
};

ReferenceTriangle reference_of(const Case& c) {
  geometry::Triangle5D t;
  for (std::size_t i = 0; i < 3; ++i) t.open[i] = t.close[i] = testing::clip_of(c.s[i], c.w[i]);
  return ReferenceTriangle(t, 0.5f, 0.1f, kViewport);
}

TextureSpaceGrid grid_of(const Case& c) {
  return TextureSpaceGrid(reference_of(c), c.p, texel_band<float>(c.aas), texel_footprint(c.aas));
}

TEST(TextureSpaceFootprint, IsAasCellOrThePixelsAxes) {
  const Footprint none = texel_footprint(setup(0.7f, 1.0f, 1.0f));
  EXPECT_EQ(none.a, glm::vec2(1.0f, 0.0f));  // DS's and the reference's: the pixel's axes
  EXPECT_EQ(none.b, glm::vec2(0.0f, 1.0f));
  const Footprint iso = texel_footprint(setup(0.7f, 3.0f, 3.0f));
  EXPECT_EQ(iso.a, glm::vec2(3.0f, 0.0f));
  const AasSetupT<float> s = setup(0.7f, 4.0f, 2.0f);
  const Footprint f = texel_footprint(s);
  EXPECT_NEAR(f.a.x, 4.0f * std::cos(0.7f), 1e-6f);
  EXPECT_NEAR(f.a.y, 4.0f * std::sin(0.7f), 1e-6f);
  EXPECT_NEAR(f.a.x * f.b.x + f.a.y * f.b.y, 0.0f, 1e-6f);
  EXPECT_NEAR(std::hypot(f.b.x, f.b.y), 2.0f, 1e-6f);
  const Case c{{glm::vec2{100, 100}, glm::vec2{900, 120}, glm::vec2{300, 650}},
               {3.0f, 3.0f, 3.0f},
               {glm::vec2{0, 0}, glm::vec2{1, 0}, glm::vec2{0, 1}},
               s};
  ASSERT_NE(grid_of(c).prefilter(), nullptr);
  EXPECT_EQ(grid_of(c).prefilter()->a, f.a);
}

// p at screen point x in double: the screen barycentrics λ, then perspective-correct
// bᵢ = (λᵢ/wᵢ) / Σ λⱼ/wⱼ.
glm::dvec2 p_brute(const Case& c, glm::dvec2 x) {
  const glm::dvec2 a = glm::dvec2(c.s[0]), b = glm::dvec2(c.s[1]), d = glm::dvec2(c.s[2]);
  const double area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
  const double l1 = ((x.x - a.x) * (d.y - a.y) - (d.x - a.x) * (x.y - a.y)) / area;
  const double l2 = ((b.x - a.x) * (x.y - a.y) - (x.x - a.x) * (b.y - a.y)) / area;
  const std::array<double, 3> l = {1.0 - l1 - l2, l1, l2};
  double sum = 0.0;
  glm::dvec2 p(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    sum += l[i] / c.w[i];
    p += (l[i] / c.w[i]) * glm::dvec2(c.p[i]);
  }
  return p / sum;
}

struct BruteLevels {
  double limit_u, limit_v;  // the largest alias-free cells, times the tolerance
};

// dp/dx by central differences, its inverse's columns c_u, c_v, and 1.01/(2·h(c)).
BruteLevels levels_brute(const Case& c, glm::dvec2 x) {
  const double e = 1e-3;
  const glm::dvec2 px =
      (p_brute(c, x + glm::dvec2(e, 0)) - p_brute(c, x - glm::dvec2(e, 0))) / (2 * e);
  const glm::dvec2 py =
      (p_brute(c, x + glm::dvec2(0, e)) - p_brute(c, x - glm::dvec2(0, e))) / (2 * e);
  // J = [[∂pu/∂x, ∂pu/∂y], [∂pv/∂x, ∂pv/∂y]]
  const double det = px.x * py.y - py.x * px.y;
  const double cux = py.y / det, cuy = -px.y / det;  // J⁻¹ column u
  const double cvx = -py.x / det, cvy = px.x / det;  // J⁻¹ column v
  return {1.01 / (2.0 * support_brute(cux, cuy, c.aas)),
          1.01 / (2.0 * support_brute(cvx, cvy, c.aas))};
}

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<float> pos(100.0f, 1100.0f), depth(0.5f, 20.0f), uv(-4.0f, 4.0f),
      angle(0.0f, 6.2831853f), d(1.0f, 8.0f), texels(8.0f, 1024.0f);
  Case c;
  for (;;) {
    for (std::size_t i = 0; i < 3; ++i) {
      c.s[i] = {pos(rng), pos(rng) * 0.6f};
      c.w[i] = depth(rng);
    }
    const glm::vec2 a = c.s[1] - c.s[0], b = c.s[2] - c.s[0];
    if (std::fabs(a.x * b.y - a.y * b.x) > 2000.0f) break;  // not a sliver
  }
  const float t = texels(rng);
  TexelParam p;
  do {
    p = texel_param({glm::vec2{uv(rng), uv(rng)}, {uv(rng), uv(rng)}, {uv(rng), uv(rng)}}, {t, t});
  } while (p.barycentric);
  c.p = p.p;
  c.aas = setup(angle(rng), d(rng), d(rng));
  return c;
}

// A point well inside the triangle.
glm::vec2 inside_point(const Case& c, std::mt19937_64& rng) {
  std::uniform_real_distribution<float> u(0.1f, 0.8f);
  float a = u(rng), b = u(rng);
  if (a + b > 0.9f) {
    a = 0.9f - a;
    b = 0.9f - b;
  }
  return c.s[0] + a * (c.s[1] - c.s[0]) + b * (c.s[2] - c.s[0]);
}

// Whether log2 v is within `tol` of an integer, i.e. v within 1.4% (for 0.02) of a power of two,
// where float rounding may pick either level.
bool near_power_of_two(double v, double tol = 0.02) {
  const double l = std::log2(v);
  return std::fabs(l - std::round(l)) < tol;
}

// texel_level and texel_scale, read from and built as float bits, are the clamped std::ilogb and
// std::ldexp they replace: over random bit patterns (subnormals, huge values, NaN, infinities,
// zeros of both signs) and every level, bit for bit.
TEST(TextureSpaceGrid, LevelAndScaleAreTheLibrarysIlogbAndLdexp) {
  std::mt19937 rng(5);
  for (int n = 0; n < 200000; ++n) {
    const float x = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    const int want = !(x > 0.0f) ? kTexelLevelMin
                     : !std::isfinite(x)
                         ? kTexelLevelMax
                         : std::clamp(std::ilogb(x), kTexelLevelMin, kTexelLevelMax);
    ASSERT_EQ(texel_level(x), want) << x;
    const int k = kTexelLevelMin + static_cast<int>(rng() % (kTexelLevelMax - kTexelLevelMin + 1));
    const float scaled = x * texel_scale(k), library = std::ldexp(x, k);
    if (std::isnan(library)) {
      ASSERT_TRUE(std::isnan(scaled)) << x << " " << k;
    } else {
      ASSERT_EQ(std::bit_cast<std::uint32_t>(scaled), std::bit_cast<std::uint32_t>(library))
          << x << " " << k;
    }
  }
  for (const float edge : {std::numeric_limits<float>::denorm_min(),
                           std::numeric_limits<float>::min(), 1.0f, 0x1p24f, 0x1p25f}) {
    EXPECT_EQ(texel_level(edge), std::clamp(std::ilogb(edge), kTexelLevelMin, kTexelLevelMax));
  }
}

TEST(TextureSpaceGrid, LevelsAreTheCoarsestAliasFreeCellsAtThePoint) {
  std::mt19937_64 rng(13);
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Case c = random_case(rng);
    const TextureSpaceGrid g = grid_of(c);
    for (int k = 0; k < 4; ++k) {
      const glm::vec2 x = inside_point(c, rng);
      const BruteLevels want = levels_brute(c, glm::dvec2(x));
      const glm::dvec2 q = p_brute(c, glm::dvec2(x));
      const TexelLevels got = g.levels_at(x, glm::vec2(q));
      if (near_power_of_two(want.limit_u) || near_power_of_two(want.limit_v)) continue;
      if (want.limit_u < std::ldexp(1.0, kTexelLevelMin + 1) ||
          want.limit_u > std::ldexp(1.0, kTexelLevelMax - 1))
        continue;
      // 2^L ≤ limit < 2^(L+1): the cells keep the band, and the next level's would not.
      EXPECT_EQ(got.u, static_cast<int>(std::floor(std::log2(want.limit_u)))) << trial;
      EXPECT_EQ(got.v, static_cast<int>(std::floor(std::log2(want.limit_v)))) << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 400);
}

TEST(TextureSpaceGrid, CellsAreTheTexelsOfThePointAtItsLevel) {
  std::mt19937_64 rng(14);
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Case c = random_case(rng);
    const TextureSpaceGrid g = grid_of(c);
    for (int k = 0; k < 8; ++k) {
      const glm::vec2 x = inside_point(c, rng);
      const Cell cell = g.cell_of(x);
      const int lu = TextureSpaceGrid::level_of(cell.x), lv = TextureSpaceGrid::level_of(cell.y);
      const glm::dvec2 q = p_brute(c, glm::dvec2(x));
      const TexelLevels at = g.levels_at(x, glm::vec2(q));
      EXPECT_EQ(lu, at.u);
      EXPECT_EQ(lv, at.v);
      const double fu = std::ldexp(q.x, -lu), fv = std::ldexp(q.y, -lv);
      // Float barycentrics put p within a few millionths of the vertices' texel coordinates
      // (Σ bᵢ pᵢ with |pᵢ| up to 4096 texels) of the double value: skip points that near an edge.
      double p_max = 0.0;
      for (const glm::vec2& v : c.p)
        p_max = std::max({p_max, double{std::fabs(v.x)}, double{std::fabs(v.y)}});
      const double margin_u = 1e-3 + std::ldexp(1e-5 * p_max, -lu);
      const double margin_v = 1e-3 + std::ldexp(1e-5 * p_max, -lv);
      if (std::fabs(fu - std::round(fu)) < margin_u || std::fabs(fv - std::round(fv)) < margin_v)
        continue;
      const double cu = std::floor(fu), cv = std::floor(fv);
      // The centre maps back to the middle of the cell in parameter space, within the rounding
      // of its float screen position (a few ulps of |x₀|, through dp/dx: a cell far finer than a
      // pixel can be a fraction of an ulp wide) and of p's float interpolation.
      const glm::vec2 m = g.cell_center(cell);
      const glm::dvec2 qm = p_brute(c, glm::dvec2(m));
      const double e = 1e-3;
      const glm::dvec2 dx =
          (p_brute(c, glm::dvec2(m) + glm::dvec2(e, 0)) - p_brute(c, glm::dvec2(m))) / e;
      const glm::dvec2 dy =
          (p_brute(c, glm::dvec2(m) + glm::dvec2(0, e)) - p_brute(c, glm::dvec2(m))) / e;
      const double ulps = 8.0 * 6e-8 * (std::fabs(m.x) + std::fabs(m.y));  // px
      const double tol_u =
          1e-2 + 1e-5 * std::fabs(cu) + std::ldexp((std::fabs(dx.x) + std::fabs(dy.x)) * ulps, -lu);
      const double tol_v =
          1e-2 + 1e-5 * std::fabs(cv) + std::ldexp((std::fabs(dx.y) + std::fabs(dy.y)) * ulps, -lv);
      EXPECT_NEAR(std::ldexp(qm.x, -lu), cu + 0.5, tol_u) << trial;
      EXPECT_NEAR(std::ldexp(qm.y, -lv), cv + 0.5, tol_v) << trial;
      // A quad's lanes are the cells of its 2×2 block at the same level.
      const cache::QuadKey key = quad_key(0, 0, cell);
      EXPECT_EQ(lane_cell(key.qx, key.qy, lane_of(cell)).x, cell.x);
      EXPECT_EQ(lane_cell(key.qx, key.qy, lane_of(cell)).y, cell.y);
      for (int lane = 0; lane < 4; ++lane) {
        const Cell l = lane_cell(key.qx, key.qy, lane);
        EXPECT_EQ(TextureSpaceGrid::level_of(l.x), lu);
        EXPECT_EQ(TextureSpaceGrid::level_of(l.y), lv);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 900);
}

TEST(TextureSpaceGrid, MoreBlurNeverGivesFinerCells) {
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 200; ++trial) {
    Case c = random_case(rng);
    const glm::vec2 x = inside_point(c, rng);
    const glm::vec2 q(p_brute(c, glm::dvec2(x)));
    const TexelLevels base = grid_of(c).levels_at(x, q);
    c.aas.d_par *= 2.0f;
    const TexelLevels more = grid_of(c).levels_at(x, q);
    EXPECT_GE(more.u, base.u) << trial;
    EXPECT_GE(more.v, base.v) << trial;
  }
}

// No blur, one depth, texel coordinates = the screen's pixel coordinates: 1-texel cells that are
// DS's 1-px cells, and quads DS's quads.
TEST(TextureSpaceGrid, OneTexelPerPixelAlongTheScreenAxesIsDs) {
  Case c;
  c.s = {glm::vec2{100, 100}, glm::vec2{900, 120}, glm::vec2{300, 650}};
  c.w = {3.0f, 3.0f, 3.0f};
  c.p = c.s;
  c.aas = setup(0.0f, 1.0f, 1.0f);
  const TextureSpaceGrid g = grid_of(c);
  const DsGrid ds(1.0f);
  std::mt19937_64 rng(17);
  int same = 0, checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::vec2 x = inside_point(c, rng);
    const Cell t = g.cell_of(x), d = ds.cell_of(x);
    ASSERT_EQ(TextureSpaceGrid::level_of(t.x), 0);
    ASSERT_EQ(TextureSpaceGrid::level_of(t.y), 0);
    const cache::QuadKey kt = quad_key(0, 0, t), kd = quad_key(0, 0, d);
    if (std::fabs(x.x - std::round(x.x)) < 1e-3f || std::fabs(x.y - std::round(x.y)) < 1e-3f)
      continue;
    ++checked;
    // Level 0's field adds 32·2^25 to a cell's coordinates, 32·2^24 to its quad's.
    if (lane_of(t) == lane_of(d) && kt.qx - kd.qx == 32 * (1 << 24) &&
        kt.qy - kd.qy == 32 * (1 << 24))
      ++same;
    const glm::vec2 m = g.cell_center(t), md = ds.cell_center(d);
    EXPECT_NEAR(m.x, md.x, 1e-3f);
    EXPECT_NEAR(m.y, md.y, 1e-3f);
  }
  EXPECT_EQ(same, checked);
}

TEST(TextureSpaceGrid, NonFiniteAndFarOffPointsStayRepresentable) {
  std::mt19937_64 rng(18);
  const Case c = random_case(rng);
  const TextureSpaceGrid g = grid_of(c);
  for (const glm::vec2 x : {glm::vec2{1e30f, -1e30f}, glm::vec2{NAN, 0.0f},
                            glm::vec2{INFINITY, 5.0f}, glm::vec2{-3e38f, 3e38f}}) {
    const Cell cell = g.cell_of(x);
    const int lu = TextureSpaceGrid::level_of(cell.x), lv = TextureSpaceGrid::level_of(cell.y);
    EXPECT_GE(lu, kTexelLevelMin);
    EXPECT_LE(lu, kTexelLevelMax);
    EXPECT_GE(lv, kTexelLevelMin);
    EXPECT_LE(lv, kTexelLevelMax);
    const glm::vec2 m = g.cell_center(cell);
    EXPECT_FALSE(std::isnan(m.x) || std::isnan(m.y));
  }
}

}  // namespace
}  // namespace blursim::shading
