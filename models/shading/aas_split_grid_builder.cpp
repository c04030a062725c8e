// AAS with its bounds per sub-triangle (shading.mode aas_split, MODEL.md §5.6): a what-if that
// asks whether the per-primitive motion bound is what loses on large triangles whose motion
// diverges (a dolly over a floor). A primitive whose reference edges are all at most
// aas.split_px long is set up as in AAS; a longer one is also cut into n × n sub-triangles
// (n = ⌈longest edge / aas.split_px⌉, at most kMaxSplits), each the surface between surface
// points of the primitive, with the AAS setup of its own, and the cut is kept where it is
// expected to need fewer quads than the whole primitive's grid (a translation: never). Every
// setup run is counted.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "models/shading/aas_counted_setup.hpp"
#include "models/shading/aas_grid.hpp"
#include "models/shading/aas_split_grid.hpp"
#include "models/shading/shading_grid_registry.hpp"

namespace blursim::shading {
namespace {

// [choice] at most 32 sub-triangles per edge, 32² = 1,024 per primitive: the setups, and the
// grids a primitive keeps while it is rasterized (2·32² slots), stay bounded; a longer edge gets
// longer sub-edges.
constexpr std::int32_t kMaxSplits = 32;
// A primitive longer than this (px) is not split: its sub-triangles' cells would not fit the
// 32-bit cell coordinates.
constexpr double kMaxSplitLength = 1.0e8;
// Nor is one of less than half a square pixel (twice its area below 1), a sliver that covers few
// samples and whose screen barycentrics would be ill-conditioned.
constexpr double kMinSplitArea2 = 1.0;
// The stride of the stored cells must keep 2·n·stride within 32 bits.
constexpr std::int64_t kMaxStride = std::int64_t{1} << 24;

// The grid of one setup: its AAS grid, or the pixel-aligned 1-px grid for 1-px spacings (the
// unit-grid rule of §4; AasGrid with e∥ = (1, 0), d = 1 and origin 0 gives its cells exactly).
AasGrid grid_of(const AasSetupT<float>& setup) {
  if (setup.d_par == 1.0f && setup.d_perp == 1.0f) return AasGrid(AasSetupT<float>{});
  return AasGrid(setup);
}

std::int32_t floor_even(std::int64_t v) {
  return static_cast<std::int32_t>(v >= 0 ? v - (v % 2) : v - ((v % 2) + 2) % 2);
}

class AasSplitGridBuilder final : public GridBuilder {
 public:
  explicit AasSplitGridBuilder(const GridFrameSettings& s)
      : camera_(aas_camera(s)),
        params_(aas_params(s)),
        split_px_(static_cast<double>(s.aas_split_px)),
        unit_grid_(1.0f) {}

  const ShadingGrid& grid_for(const geometry::Triangle5D& tri, const ReferenceTriangle* reference,
                              const PrimitiveTexture&, GridSetupReport& report) override {
    report = {};
    if (!reference) return unit_grid_;
    const std::array<glm::vec2, 3>& s = reference->screen_vertices();
    const glm::dvec2 s0(s[0]), e1 = glm::dvec2(s[1]) - s0, e2 = glm::dvec2(s[2]) - s0;
    const double det = e1.x * e2.y - e1.y * e2.x;
    double longest = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
      longest = std::max(longest, glm::length(glm::dvec2(s[(k + 1) % 3]) - glm::dvec2(s[k])));
    const std::int32_t n = !(std::fabs(det) >= kMinSplitArea2) || !(longest <= kMaxSplitLength)
                               ? 1
                               : static_cast<std::int32_t>(std::clamp(
                                     std::ceil(longest / split_px_), 1.0, double{kMaxSplits}));
    const AasSetupT<float> setup =
        counted_aas_setup(aas_primitive(tri, *reference), camera_, params_, report);
    if (n > 1) {
      // The cut is kept only where it is estimated to need fewer quads than the whole
      // primitive's grid; either way, every setup it ran is counted.
      GridSetupReport cut;
      double cut_quads = 0.0;
      if (split(tri, *reference, n, det, s0, e1, e2, cut, cut_quads) &&
          cut_quads < expected_quads(setup, s)) {
        cut.add_work(report);
        report = cut;
        return *split_;
      }
      report.add_work(cut);
    }
    if (setup.d_par == 1.0f && setup.d_perp == 1.0f) return unit_grid_;
    whole_.emplace(setup);
    return *whole_;
  }

 private:
  // The expected number of quads (2d∥ × 2d⊥ cells at a random offset) that meet the triangle
  // `v` in the grid of `setup`: (A + a·h⊥ + b·h∥ + a·b)/(a·b), with a = 2d∥, b = 2d⊥, A its area
  // and h∥, h⊥ its extents along e∥ and e⊥ (the area of its Minkowski sum with a quad, exact
  // for a convex region).
  static double expected_quads(const AasSetupT<float>& setup, const std::array<glm::vec2, 3>& v) {
    const glm::dvec2 e(setup.e_par_x, setup.e_par_y), p(-e.y, e.x);
    double lo_par = HUGE_VAL, hi_par = -HUGE_VAL, lo_perp = HUGE_VAL, hi_perp = -HUGE_VAL;
    for (const glm::vec2& x : v) {
      const double a = glm::dot(glm::dvec2(x), e), b = glm::dot(glm::dvec2(x), p);
      lo_par = std::min(lo_par, a);
      hi_par = std::max(hi_par, a);
      lo_perp = std::min(lo_perp, b);
      hi_perp = std::max(hi_perp, b);
    }
    const glm::dvec2 u = glm::dvec2(v[1]) - glm::dvec2(v[0]),
                     w = glm::dvec2(v[2]) - glm::dvec2(v[0]);
    const double area = 0.5 * std::fabs(u.x * w.y - u.y * w.x);
    const double a = 2.0 * setup.d_par, b = 2.0 * setup.d_perp;
    return (area + a * (hi_perp - lo_perp) + b * (hi_par - lo_par) + a * b) / (a * b);
  }

  // Sets up the n² sub-triangles (2·n² slots) into split_, and sums their expected quads; false
  // (nothing kept) when their cells would not fit the stored coordinates.
  bool split(const geometry::Triangle5D& tri, const ReferenceTriangle& ref, std::int32_t n,
             double det, glm::dvec2 s0, glm::dvec2 e1, glm::dvec2 e2, GridSetupReport& report,
             double& quads) {
    auto subs = std::make_shared<std::vector<AasSplitGrid::Sub>>();
    subs->reserve(2 * static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    std::int64_t stride = 2;
    const double inv_n = 1.0 / n;
    for (std::int32_t j = 0; j < n; ++j)
      for (std::int32_t i = 0; i < n; ++i)
        for (int upper = 0; upper < 2; ++upper) {
          // Beyond the last diagonal there are no sub-triangles, and on it no upper one: the
          // slots stay unused (AasSplitGrid::sub never reads them).
          if (i + j > n - 1 || (upper && i + j == n - 1)) {
            subs->push_back(AasSplitGrid::Sub{grid_of(AasSetupT<float>{})});
            continue;
          }
          // The corners in (β₁, β₂)·n: (i, j), (i+1, j), (i, j+1), or the upper triangle's.
          const std::array<glm::ivec2, 3> corners =
              upper ? std::array<glm::ivec2, 3>{{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}}
                    : std::array<glm::ivec2, 3>{{{i, j}, {i + 1, j}, {i, j + 1}}};
          AasPrimitive prim;
          prim.moves = tri.moves;
          prim.defocused = tri.defocused;
          for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec2 sigma = s0 + (corners[k].x * inv_n) * e1 + (corners[k].y * inv_n) * e2;
            prim.reference_screen[k] = glm::vec2(sigma);
            // The surface point seen there: the primitive's clip positions at its
            // perspective-correct barycentrics, at both shutter ends.
            bool inside = false;
            const std::array<float, 3> b = ref.barycentrics_at(prim.reference_screen[k], inside);
            prim.open[k] = b[0] * tri.open[0] + b[1] * tri.open[1] + b[2] * tri.open[2];
            prim.close[k] = b[0] * tri.close[0] + b[1] * tri.close[1] + b[2] * tri.close[2];
          }
          const AasSetupT<float> setup = counted_aas_setup(prim, camera_, params_, report);
          quads += expected_quads(setup, prim.reference_screen);
          AasSplitGrid::Sub sub{grid_of(setup)};
          std::int64_t lo_x = std::numeric_limits<std::int64_t>::max(), lo_y = lo_x;
          std::int64_t hi_x = std::numeric_limits<std::int64_t>::min(), hi_y = hi_x;
          for (const glm::vec2& v : prim.reference_screen) {
            const Cell c = sub.grid.cell_of(v);
            lo_x = std::min<std::int64_t>(lo_x, c.x);
            hi_x = std::max<std::int64_t>(hi_x, c.x);
            lo_y = std::min<std::int64_t>(lo_y, c.y);
            hi_y = std::max<std::int64_t>(hi_y, c.y);
          }
          sub.base_x = floor_even(lo_x - 2);
          sub.base_y = floor_even(lo_y - 2);
          stride = std::max({stride, hi_x - sub.base_x + 3, hi_y - sub.base_y + 3});
          subs->push_back(sub);
        }
    stride += stride % 2;
    if (stride > kMaxStride / n) return false;
    AasSplitGrid::BarycentricMap map;
    const glm::dvec2 m1 = glm::dvec2(e2.y, -e2.x) / det, m2 = glm::dvec2(-e1.y, e1.x) / det;
    map.m1 = glm::vec2(m1);
    map.m2 = glm::vec2(m2);
    map.c1 = static_cast<float>(-glm::dot(m1, s0));
    map.c2 = static_cast<float>(-glm::dot(m2, s0));
    split_.emplace(map, n, static_cast<std::int32_t>(stride), std::move(subs));
    return true;
  }

  AasCamera camera_;
  AasParams params_;
  double split_px_;
  DsGrid unit_grid_;  // the 1-px DS grid of unreduced primitives
  std::optional<AasGrid> whole_;
  std::optional<AasSplitGrid> split_;
};

std::unique_ptr<GridBuilder> make_aas_split(const GridFrameSettings& s) {
  return std::make_unique<AasSplitGridBuilder>(s);
}

}  // namespace

BLURSIM_REGISTER(ShadingGridRegistry, "aas_split", 2, &make_aas_split);

}  // namespace blursim::shading
