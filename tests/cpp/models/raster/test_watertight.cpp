// Watertightness of the coverage test (MODEL.md §3, shared edges): closed or edge-sharing meshes,
// static, moving and defocused, with samples exactly on shared edges and vertices (dyadic grids
// whose edge values are computed exactly) and random samples: every sample inside the
// silhouette is covered exactly once.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "coverage_reference.hpp"
#include "models/raster/coverage.hpp"
#include "random_geometry.hpp"

namespace blursim::test {
namespace {

using raster::CoverageTester;
using raster::SampleHit;
using raster::TestResult;

struct Mesh {
  std::vector<glm::vec4> open, close;
  std::vector<std::array<int, 3>> tris;
};

struct Testers {
  std::vector<raster::CoverageTester> t;
  int count(float x, float y, float u, float v, float time) const {
    int n = 0;
    raster::SampleHit hit;
    for (const auto& c : t)
      if (c.test(x, y, u, v, time, hit) == raster::TestResult::covered) ++n;
    return n;
  }
};

Testers testers(const Mesh& m, const geometry::LensShear& lens, bool moves, bool defocus, bool cull,
                float near = 0.05f) {
  Testers out;
  const geometry::EffectSwitches fx{moves, defocus, false};
  for (const auto& tr : m.tris) {
    const auto a = static_cast<std::size_t>(tr[0]), b = static_cast<std::size_t>(tr[1]),
               c = static_cast<std::size_t>(tr[2]);
    out.t.emplace_back(geometry::make_triangle(m.open[a], m.open[b], m.open[c], m.close[a],
                                               m.close[b], m.close[c], lens, fx, 0.5f),
                       near, cull);
  }
  return out;
}

// An n×n grid of cells on (i, j) ∈ [0, n]², two triangles per cell with alternating diagonals,
// vertex positions given by `at(i, j)`.
template <class F>
Mesh grid(int n, F at) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.open.push_back(at(i, j));
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.tris.push_back({a, b, c});
        m.tris.push_back({a, c, d});
      } else {
        m.tris.push_back({a, b, d});
        m.tris.push_back({b, c, d});
      }
    }
  m.close = m.open;
  return m;
}

// ---- Dyadic grids: every vertex, edge midpoint and cell centre is an exact sample -------------

struct DyadicCase {
  const char* name;
  glm::vec4 motion;  // added to every vertex at t = 1
  float kx, focus;   // lens (w = 1 everywhere, so the shear is a translation by u·kx·(1 − F))
  bool moves, defocus;
  float w;  // common clip w (a power of two: projections stay exact)
};

class DyadicGrid : public ::testing::TestWithParam<DyadicCase> {};

TEST_P(DyadicGrid, EverySharedEdgeAndVertexSampleIsCoveredExactlyOnce) {
  const DyadicCase c = GetParam();
  constexpr int n = 8;
  const float step = 0.1875f;  // 1.5 / 8
  // Interior vertices are jittered by multiples of 1/64 (exact), the border is straight.
  auto jitter = [](int i, int j) { return static_cast<float>(((i * 7 + j * 3) % 5) - 2) / 64.0f; };
  Mesh m = grid(n, [&](int i, int j) {
    const bool border = i == 0 || j == 0 || i == n || j == n;
    const float x = -0.75f + step * static_cast<float>(i) + (border ? 0.0f : jitter(i, j));
    const float y = -0.75f + step * static_cast<float>(j) + (border ? 0.0f : jitter(j, i));
    return glm::vec4(x * c.w, y * c.w, 0.5f * c.w, c.w);
  });
  for (auto& p : m.close) p += c.motion * c.w;
  const geometry::LensShear lens{c.kx, c.kx, c.focus};
  for (bool cull : {false, true}) {
    const Testers ts = testers(m, lens, c.moves, c.defocus, cull);
    // Time and lens values that keep every position dyadic.
    for (float t : {0.0f, 0.25f, 0.5f, 0.75f}) {
      for (float u : {0.0f, 0.5f, -0.75f}) {
        const float tt = c.moves ? t : 0.5f;
        const float uu = c.defocus ? u : 0.0f;
        const float shift = uu * c.kx * (c.w - c.focus) / c.w;
        auto pos = [&](int k, float add) {
          const glm::vec4 p =
              m.open[static_cast<std::size_t>(k)] +
              tt * (m.close[static_cast<std::size_t>(k)] - m.open[static_cast<std::size_t>(k)]);
          return glm::vec2(p.x / c.w + shift, p.y / c.w + shift * add);
        };
        // Vertices and edge midpoints, the border excluded.
        std::map<std::pair<float, float>, bool> samples;  // position -> on the border
        const float lo = -0.75f + tt * c.motion.x + shift, hi = lo + 1.5f;
        const float loy = -0.75f + tt * c.motion.y + shift, hiy = loy + 1.5f;
        for (const auto& tr : m.tris)
          for (int e = 0; e < 3; ++e) {
            const glm::vec2 a = pos(tr[static_cast<std::size_t>(e)], 1.0f);
            const glm::vec2 b = pos(tr[static_cast<std::size_t>((e + 1) % 3)], 1.0f);
            const glm::vec2 mid = 0.5f * (a + b);
            for (glm::vec2 s :
                 {a, mid, (a + b + pos(tr[static_cast<std::size_t>((e + 2) % 3)], 1.0f)) / 3.0f}) {
              const bool border = s.x <= lo || s.x >= hi || s.y <= loy || s.y >= hiy;
              samples[{s.x, s.y}] = border;
            }
          }
        int inner = 0;
        for (const auto& [s, border] : samples) {
          const int k = ts.count(s.first, s.second, uu, uu, tt);
          if (border) {
            EXPECT_LE(k, 1) << c.name << " border sample (" << s.first << ", " << s.second << ")";
          } else {
            ++inner;
            EXPECT_EQ(k, 1) << c.name << " cull " << cull << " t " << tt << " u " << uu
                            << " sample (" << s.first << ", " << s.second << ")";
          }
        }
        EXPECT_GT(inner, 200);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DyadicGrid,
    ::testing::Values(DyadicCase{"static", glm::vec4(0), 0, 1, false, false, 1.0f},
                      DyadicCase{"static_w2", glm::vec4(0), 0, 1, false, false, 2.0f},
                      DyadicCase{"moving", glm::vec4(0.25f, -0.125f, 0, 0), 0, 1, true, false,
                                 1.0f},
                      DyadicCase{"defocused", glm::vec4(0), 0.25f, 2.0f, false, true, 1.0f},
                      DyadicCase{"moving_defocused", glm::vec4(-0.5f, 0.375f, 0, 0), 0.125f, 3.0f,
                                 true, true, 1.0f}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

// ---- Perspective grids in a clip-space plane, moving and defocused: random samples ------------

// Signed, normalised homogeneous edge value of A→B at s.
double edge(const Vec3d& a, const Vec3d& b, const Vec3d& s) {
  return dot(s, cross(a, b)) / (norm(a) * norm(b) * norm(s));
}

TEST(Watertight, PerspectivePlanarGridMovingAndDefocused) {
  GeometryRng rng(99);
  constexpr int n = 10;
  long inner_samples = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // A plane C + a·A + b·B in (x, y, w) with w ∈ [1, 3] over the grid.
    const Vec3d C{rng.uniform(-1, 0), rng.uniform(-1, 0), rng.uniform(1.5, 2.0)};
    const Vec3d A{rng.uniform(1.0, 2.0), rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 0.5)};
    const Vec3d B{rng.uniform(-0.3, 0.3), rng.uniform(1.0, 2.0), rng.uniform(-0.5, 0.5)};
    std::vector<double> ja((n + 1) * (n + 1)), jb(ja.size());
    for (std::size_t k = 0; k < ja.size(); ++k) {
      ja[k] = rng.uniform(-0.3, 0.3) / n;
      jb[k] = rng.uniform(-0.3, 0.3) / n;
    }
    Mesh m = grid(n, [&](int i, int j) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      const auto k = static_cast<std::size_t>(j * (n + 1) + i);
      const double a = static_cast<double>(i) / n + (border ? 0 : ja[k]);
      const double b = static_cast<double>(j) / n + (border ? 0 : jb[k]);
      const double x = C.x + a * A.x + b * B.x, y = C.y + a * A.y + b * B.y,
                   w = C.z + a * A.z + b * B.z;
      return glm::vec4(static_cast<float>(x), static_cast<float>(y), static_cast<float>(0.9 * w),
                       static_cast<float>(w));
    });
    // Motion: one rotation + translation of the whole plane (a common linear map keeps the
    // tessellation unfolded at every t).
    const double ang = trial % 3 == 0 ? 0.0 : rng.uniform(-0.8, 0.8);
    const double dx = rng.uniform(-0.5, 0.5), dy = rng.uniform(-0.5, 0.5),
                 dw = rng.uniform(-0.3, 0.3);
    for (auto& p : m.close) {
      const double x = p.x, y = p.y;
      p.x = static_cast<float>(std::cos(ang) * x - std::sin(ang) * y + dx);
      p.y = static_cast<float>(std::sin(ang) * x + std::cos(ang) * y + dy);
      p.w = static_cast<float>(p.w + dw);
    }
    const bool moves = trial % 2 == 0, defocus = trial % 4 < 2 || trial >= 8;
    const auto lens =
        geometry::make_lens_shear(1.2f, 1.2f, static_cast<float>(rng.uniform(0.05, 0.4)),
                                  static_cast<float>(rng.uniform(1.0, 3.0)));
    const Testers ts = testers(m, lens, moves, defocus, trial % 3 == 1);
    const auto tri0 =
        geometry::make_triangle(m.open[0], m.open[1], m.open[2], m.close[0], m.close[1], m.close[2],
                                lens, {moves, defocus, false}, 0.5f);
    const int corners[4] = {0, n, (n + 1) * (n + 1) - 1, n * (n + 1)};
    for (int s = 0; s < 3000; ++s) {
      double u = 0, v = 0;
      rng.disk(u, v);
      const double t = rng.uniform(0, 1);
      const float fu = static_cast<float>(u), fv = static_cast<float>(v),
                  ft = static_cast<float>(t);
      // The sheared outer corners at (u, v, t), as the reference sees them.
      Vec3d q[4];
      double cx = 0, cy = 0;
      for (int k = 0; k < 4; ++k) {
        const auto ck = static_cast<std::size_t>(corners[k]);
        const double tt = moves ? static_cast<double>(ft) : 0.5;
        const glm::vec4 a = m.open[ck], b = m.close[ck];
        const double x = a.x + tt * (double{b.x} - a.x), y = a.y + tt * (double{b.y} - a.y),
                     w = a.w + tt * (double{b.w} - a.w);
        const double uu = defocus ? double{fu} : 0.0, vv = defocus ? double{fv} : 0.0;
        q[k] = {x + uu * tri0.lens.kx * (w - tri0.lens.focus),
                y + vv * tri0.lens.ky * (w - tri0.lens.focus), w};
        cx += q[k].x / w / 4;
        cy += q[k].y / w / 4;
      }
      const float x = static_cast<float>(cx + rng.uniform(-1.2, 1.2));
      const float y = static_cast<float>(cy + rng.uniform(-1.2, 1.2));
      const Vec3d sv{x, y, 1};
      double lo = 1e9;
      const double orient = edge(q[0], q[1], q[2]) > 0 ? 1 : -1;
      for (int k = 0; k < 4; ++k) {
        const double e = orient * edge(q[k], q[(k + 1) % 4], sv);
        lo = std::min(lo, e);
      }
      const int k = ts.count(x, y, fu, fv, ft);
      if (lo > 1e-5) {
        ++inner_samples;
        ASSERT_EQ(k, 1) << "trial " << trial << " sample (" << x << ", " << y << ", " << u << ", "
                        << v << ", " << t << ")";
      } else if (lo < -1e-5) {
        ASSERT_EQ(k, 0) << "trial " << trial << " outside sample covered";
      } else {
        ASSERT_LE(k, 1) << "trial " << trial << " border sample covered twice";
      }
    }
  }
  EXPECT_GT(inner_samples, 4000);
}

// ---- An icosphere, closed: inside its silhouette one front and one back face --------------------

Mesh icosphere(int levels, Vec3d centre, double radius) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3d> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                          {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                          {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto unit = [](Vec3d p) {
    const double l = norm(p);
    return Vec3d{p.x / l, p.y / l, p.z / l};
  };
  for (auto& p : v) p = unit(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mids;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mids.find(key);
      if (it != mids.end()) return it->second;
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      v.push_back(unit({v[ua].x + v[ub].x, v[ua].y + v[ub].y, v[ua].z + v[ub].z}));
      return mids[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : f) {
      const int a = mid(t[0], t[1]), b = mid(t[1], t[2]), c = mid(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  Mesh m;
  for (const auto& p : v) {
    const double x = centre.x + radius * p.x, y = centre.y + radius * p.y,
                 w = centre.z + radius * p.z;
    m.open.push_back(glm::vec4(static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(w - 0.05), static_cast<float>(w)));
  }
  m.close = m.open;
  m.tris = f;
  return m;
}

TEST(Watertight, IcosphereStaticMovingDefocused) {
  GeometryRng rng(5);
  const Vec3d centre{0.2, -0.1, 3.0};
  const double R = 1.0;
  const Mesh base = icosphere(2, centre, R);
  // Inscribed and circumscribed radii of the float mesh.
  double r_in = 1e9, r_out = 0;
  for (const auto& p : base.open) {
    const Vec3d d{p.x - centre.x, p.y - centre.y, p.w - centre.z};
    r_out = std::max(r_out, norm(d));
  }
  for (const auto& t : base.tris) {
    auto P = [&](int k) {
      const auto& p = base.open[static_cast<std::size_t>(k)];
      return Vec3d{p.x, p.y, p.w};
    };
    const Vec3d nrm = cross(P(t[1]) - P(t[0]), P(t[2]) - P(t[0]));
    r_in = std::min(r_in, std::fabs(dot(nrm, P(t[0]) - centre)) / norm(nrm));
  }
  ASSERT_GT(r_in, 0.9);
  struct Case {
    const char* name;
    Vec3d motion;
    float radius;
  };
  const Case cases[] = {{"static", {0, 0, 0}, 0.0f},
                        {"moving", {0.8, -0.4, 0.5}, 0.0f},
                        {"defocused", {0, 0, 0}, 0.6f},
                        {"moving_defocused", {-0.7, 0.3, -0.4}, 0.5f}};
  for (const auto& c : cases) {
    Mesh m = base;
    for (auto& p : m.close)
      p += glm::vec4(static_cast<float>(c.motion.x), static_cast<float>(c.motion.y),
                     static_cast<float>(c.motion.z), static_cast<float>(c.motion.z));
    const auto lens = geometry::make_lens_shear(1.0f, 1.0f, c.radius, 2.0f);
    const bool moves = c.motion.x != 0, defocus = c.radius > 0;
    for (bool cull : {false, true}) {
      const Testers ts = testers(m, lens, moves, defocus, cull);
      int inside = 0, outside = 0;
      for (int s = 0; s < 2500; ++s) {
        double u = 0, v = 0;
        rng.disk(u, v);
        const float fu = static_cast<float>(u), fv = static_cast<float>(v);
        const float ft = moves ? static_cast<float>(rng.uniform(0, 1)) : 0.5f;
        const Vec3d ctr{centre.x + ft * c.motion.x, centre.y + ft * c.motion.y,
                        centre.z + ft * c.motion.z};
        const float x = static_cast<float>(ctr.x / ctr.z + rng.uniform(-0.5, 0.5));
        const float y = static_cast<float>(ctr.y / ctr.z + rng.uniform(-0.5, 0.5));
        // The primary ray from lens point (u, v): origin O, direction d (coverage_reference.hpp).
        const double kx = defocus ? lens.kx : 0.0, ky = defocus ? lens.ky : 0.0, F = lens.focus;
        const Vec3d O{fu * kx * F, fv * ky * F, 0};
        const Vec3d d{x - fu * kx, y - fv * ky, 1};
        const double dist = norm(cross(ctr - O, d)) / norm(d);
        const int k = ts.count(x, y, fu, fv, ft);
        if (dist < r_in * (1 - 1e-4)) {
          ++inside;
          ASSERT_EQ(k, cull ? 1 : 2) << c.name << " cull " << cull << " sample " << s;
        } else if (dist > r_out * (1 + 1e-4)) {
          ++outside;
          ASSERT_EQ(k, 0) << c.name << " outside sample covered";
        } else {
          ASSERT_LE(k, cull ? 1 : 2) << c.name;
        }
      }
      EXPECT_GT(inside, 500) << c.name;
      EXPECT_GT(outside, 100) << c.name;
    }
  }
}

}  // namespace
}  // namespace blursim::test
