// Texture-space shading (object-space shading: Baker 2016; texel shading, Hillesland & Yang 2016)
// as a what-if beside AAS (MODEL.md §5.8): a primitive's shading cells are texels of its own
// parameterization, p = uv · texels (its texture coordinates scaled to the base-colour texture's
// size), not pixels of the screen. A cell is 2^Lu × 2^Lv texels, per axis a power of two as a
// rip-map level is, chosen at each lookup (as a texture unit chooses its level of detail) as the
// coarsest whose lattice, mapped to the screen there, samples without aliasing every frequency
// the primitive's blurred image can hold. Quads are 2×2 cells of one level, keyed by their
// primitive like every grid's.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "models/shading/aas_setup.hpp"
#include "models/shading/reference_triangle.hpp"
#include "models/shading/shading_grid.hpp"

namespace blursim::shading {

// The levels a cell may take, per axis: 2^-24 to 2^24 parameter units.
inline constexpr int kTexelLevelMin = -24, kTexelLevelMax = 24;

// [choice] As CPS's kCpsFitTolerance: a level fits when its cell is at most this factor larger
// than the largest alias-free cell, so that float rounding cannot push an exact fit down a level.
inline constexpr float kTexelFitTolerance = 1.01f;

// A primitive's parameterization: its vertices' texel coordinates, or their barycentric corners
// (0,0), (1,0), (0,1) when those span no area (no texture coordinates, or degenerate ones).
struct TexelParam {
  std::array<glm::vec2, 3> p{};
  bool barycentric = false;
};

inline TexelParam texel_param(const std::array<glm::vec2, 3>& uv, glm::vec2 texels) {
  TexelParam t;
  for (std::size_t i = 0; i < 3; ++i) t.p[i] = uv[i] * texels;
  const glm::vec2 a = t.p[1] - t.p[0], b = t.p[2] - t.p[0];
  const double area = std::fabs(static_cast<double>(a.x) * b.y - static_cast<double>(a.y) * b.x);
  const double scale = std::max(static_cast<double>(a.x) * a.x + static_cast<double>(a.y) * a.y,
                                static_cast<double>(b.x) * b.x + static_cast<double>(b.y) * b.y);
  // Spanning no area, or a sliver whose smallest angle is below about 1e-6 rad: the inverse map
  // (texel to barycentrics) would be singular.
  if (!(area > 1e-6 * scale) || !std::isfinite(scale)) {
    t.p = {glm::vec2(0.0f, 0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.0f, 1.0f)};
    t.barycentric = true;
  }
  return t;
}

// The band a primitive's cells must keep, in cycles per px: the pixel's own Nyquist box
// |ω_x|, |ω_y| ≤ ½ (what DS keeps) cut by AAS's two slabs |ω·e∥| ≤ 1/(2·d∥), |ω·e⊥| ≤ 1/(2·d⊥)
// (what the blur leaves, MODEL.md §5). A convex polygon symmetric about 0, of at most 8 vertices;
// more blur only cuts it smaller. A template over the scalar, like the AAS setup, so that the
// counting float reports its operations.
template <class T>
struct TexelBand {
  std::array<T, 8> x{}, y{};
  int n = 0;
};

template <class T>
void clip_band(TexelBand<T>& b, T nx, T ny, T h) {  // keeps ω·n ≤ h
  TexelBand<T> out;
  for (int i = 0; i < b.n; ++i) {
    const int j = i + 1 == b.n ? 0 : i + 1;
    const T di = b.x[i] * nx + b.y[i] * ny - h, dj = b.x[j] * nx + b.y[j] * ny - h;
    const bool in_i = di <= T(0.0f), in_j = dj <= T(0.0f);
    if (in_i && out.n < 8) {
      out.x[out.n] = b.x[i];
      out.y[out.n++] = b.y[i];
    }
    if (in_i != in_j && out.n < 8) {
      const T f = di / (di - dj);
      out.x[out.n] = b.x[i] + (b.x[j] - b.x[i]) * f;
      out.y[out.n++] = b.y[i] + (b.y[j] - b.y[i]) * f;
    }
  }
  b = out;
}

template <class T>
TexelBand<T> texel_band(const AasSetupT<float>& s) {
  TexelBand<T> b;
  b.n = 4;
  b.x = {T(-0.5f), T(0.5f), T(0.5f), T(-0.5f)};
  b.y = {T(-0.5f), T(-0.5f), T(0.5f), T(0.5f)};
  // A setup whose spacings are not ≥ 1 px (none AAS gives; NaN) cuts nothing.
  if (!(s.d_par >= 1.0f) || !(s.d_perp >= 1.0f)) return b;
  const T ex(s.e_par_x), ey(s.e_par_y);
  const T h_par = T(0.5f) / T(s.d_par), h_perp = T(0.5f) / T(s.d_perp);
  clip_band(b, ex, ey, h_par);
  clip_band(b, -ex, -ey, h_par);
  clip_band(b, -ey, ex, h_perp);
  clip_band(b, ey, -ex, h_perp);
  return b;
}

// The footprint the cells' shading prefilters over: the band's own, AAS's cell (d∥·e∥, d⊥·e⊥),
// or d × d px along the screen's axes when d∥ = d⊥ (DS's pixel with no blur). Not the cells':
// they are finer than the band needs wherever the texel lattice is turned against it (and by
// up to 2× per axis from the power-of-two levels), and prefiltering only over them would keep
// texture detail the blurred image cannot show, as noise.
inline Footprint texel_footprint(const AasSetupT<float>& s) {
  if (s.d_par == s.d_perp) return {{s.d_par, 0.0f}, {0.0f, s.d_par}};
  return {{s.d_par * s.e_par_x, s.d_par * s.e_par_y},
          {-s.d_perp * s.e_par_y, s.d_perp * s.e_par_x}};
}

// The level of a limit: floor(log2(limit)), its float's exponent, within [kTexelLevelMin,
// kTexelLevelMax]; NaN gives the finest level (no fit at all), ∞ (a parameterization the screen
// does not see change) the coarsest. The exponent is read from the bits (std::ilogb's value for
// a normal float; a subnormal's, below −126, clamps to the finest level either way) rather than
// by a library call at every lookup.
inline int texel_level(float limit) {
  if (!(limit > 0.0f)) return kTexelLevelMin;
  if (!std::isfinite(limit)) return kTexelLevelMax;
  const int exponent = static_cast<int>(std::bit_cast<std::uint32_t>(limit) >> 23) - 127;
  return std::clamp(exponent, kTexelLevelMin, kTexelLevelMax);
}

// 2^k as a float, for a level k in [kTexelLevelMin, kTexelLevelMax] (a normal float, exact). A
// product with it is std::ldexp(x, k): both are x·2^k rounded once, overflow and subnormal
// results included.
inline float texel_scale(int k) {
  return std::bit_cast<float>(static_cast<std::uint32_t>(127 + k) << 23);
}

struct TexelLevels {
  int u = 0, v = 0;
};

// The constants of the Jacobian of p (below): A = Σ pᵢ ⊗ ∇eᵢ (rows u and v), g = Σ ∇eᵢ and
// Σ nᵢ, from the reference triangle's edge normals nᵢ (∇eᵢ = (nᵢ.x·2/W, −nᵢ.y·2/H) px⁻¹).
template <class T>
struct TexelJacobian {
  T a_ux = T(0.0f), a_uy = T(0.0f), a_vx = T(0.0f), a_vy = T(0.0f);
  T gx = T(0.0f), gy = T(0.0f);
  T nx = T(0.0f), ny = T(0.0f), nz = T(0.0f);
};

template <class T>
TexelJacobian<T> texel_jacobian(const ReferenceTriangle& ref, const std::array<glm::vec2, 3>& p) {
  const geometry::Viewport vp = ref.viewport();
  const T kx = T(2.0f / vp.width), ky = T(-2.0f / vp.height);  // frame constants: uncounted
  const std::array<glm::vec3, 3>& n = ref.edge_normals();
  TexelJacobian<T> j;
  for (std::size_t i = 0; i < 3; ++i) {
    const T dx = T(n[i].x) * kx, dy = T(n[i].y) * ky;
    j.gx = j.gx + dx;
    j.gy = j.gy + dy;
    j.a_ux = j.a_ux + T(p[i].x) * dx;
    j.a_uy = j.a_uy + T(p[i].x) * dy;
    j.a_vx = j.a_vx + T(p[i].y) * dx;
    j.a_vy = j.a_vy + T(p[i].y) * dy;
    j.nx = j.nx + T(n[i].x);
    j.ny = j.ny + T(n[i].y);
    j.nz = j.nz + T(n[i].z);
  }
  return j;
}

// The grid. x₀'s perspective-correct barycentrics b on the reference triangle give its texel
// coordinates p(x₀) = Σ bᵢ pᵢ (the texture coordinates the shader sees there, scaled), and their
// screen Jacobian J = dp/dx (b = e/Σe with the edge functions e affine in x: J = (A − p ⊗ g)/Σe,
// A and g from the edge normals). Cells of a × b texels map to the screen lattice of a·c_u and
// b·c_v, (c_u c_v) = J⁻¹, whose alias-free box |ω·c_u|·a ≤ ½, |ω·c_v|·b ≤ ½ holds the band when
// a ≤ 1/(2·h(c_u)), b ≤ 1/(2·h(c_v)), h(c) = max over the band's vertices of |ω·c| (its support
// function). The level per axis is the largest power of two within that (times the tolerance):
// with no blur and a texture of 1 texel per px along the screen axes, 1 texel (DS's cells).
//   cell = floor(p(x₀) / 2^L) per axis.
// A cell's coordinates carry its level in their high bits, as a texel's address carries its mip
// level: x + (Lu + 32)·2^25 for x in [−2^24, 2^24) (saturated there), so that the quad of a cell
// (floor_half) and the cells of a quad (lane_cell) keep it. A cell's centre maps back through the
// parameterization's affine inverse to barycentrics, and those through the reference projection
// to x₀.
class TextureSpaceGrid final : public ShadingGrid {
 public:
  TextureSpaceGrid(const ReferenceTriangle& ref, const std::array<glm::vec2, 3>& p,
                   const TexelBand<float>& band, const Footprint& footprint)
      : ref_(ref), p_(p), band_(band), footprint_(footprint), j_(texel_jacobian<float>(ref, p)) {
    const double ax = p[1].x - p[0].x, ay = p[1].y - p[0].y;
    const double bx = p[2].x - p[0].x, by = p[2].y - p[0].y;
    const double det = ax * by - bx * ay;  // non-zero: texel_param's guarantee
    to_b_ = {by / det, -bx / det, -ay / det, ax / det};
    for (int i = 0; i < band_.n && i < 8; ++i)
      lane_mask_[static_cast<std::size_t>(i)] = std::bit_cast<float>(~std::uint32_t{0});
  }

  Cell cell_of(glm::vec2 x0) const override {
    const glm::vec2 q = texel_at(x0);
    const TexelLevels l = levels_of(local(x0, q));
    return Cell{encode(to_cell(q.x * texel_scale(-l.u)), l.u),
                encode(to_cell(q.y * texel_scale(-l.v)), l.v)};
  }
  glm::vec2 cell_center(Cell c) const override {
    const int lu = level_of(c.x), lv = level_of(c.y);
    const double qx = std::ldexp(decode(c.x, lu) + 0.5, lu) - p_[0].x;
    const double qy = std::ldexp(decode(c.y, lv) + 0.5, lv) - p_[0].y;
    const double b1 = to_b_[0] * qx + to_b_[1] * qy, b2 = to_b_[2] * qx + to_b_[3] * qy;
    const glm::vec2 x0 = ref_.shading_position(
        {static_cast<float>(1.0 - b1 - b2), static_cast<float>(b1), static_cast<float>(b2)});
    return {finite_or_edge(x0.x), finite_or_edge(x0.y)};
  }
  std::unique_ptr<ShadingGrid> clone() const override {
    return std::make_unique<TextureSpaceGrid>(*this);
  }
  const Footprint* prefilter() const override { return &footprint_; }

  // The levels at x₀, whose texel coordinates are q.
  TexelLevels levels_at(glm::vec2 x0, glm::vec2 q) const { return levels_of(local(x0, q)); }
  // The level a cell's coordinate carries.
  static int level_of(std::int32_t coordinate) {
    return static_cast<int>((static_cast<std::int64_t>(coordinate) + kRange) / (2 * kRange)) -
           kBias;
  }
  // The screen area of a cell at x₀, |det J⁻¹|·2^(Lu+Lv) px (for the tss.cell_px statistic); 0
  // where J is singular or not finite (a reference of no area, a point behind its horizon).
  double cell_px_at(glm::vec2 x0) const {
    const Local j = local(x0, texel_at(x0));
    const TexelLevels l = levels_of(j);
    const double area = static_cast<double>(j.s) * j.s / std::fabs(static_cast<double>(j.det));
    const double px = std::ldexp(area, l.u + l.v);
    return std::isfinite(px) ? px : 0.0;
  }

 private:
  static constexpr std::int64_t kRange = std::int64_t{1} << 24;  // |x| within the level's field
  static constexpr int kBias = 32;

  // p(x₀) = Σ bᵢ pᵢ, with the barycentrics the shader sees at x₀.
  glm::vec2 texel_at(glm::vec2 x0) const {
    bool inside = false;
    const std::array<float, 3> b = ref_.barycentrics_at(x0, inside);
    return b[0] * p_[0] + b[1] * p_[1] + b[2] * p_[2];
  }
  // J·Σe = M = A − q ⊗ g at x₀, its determinant and Σe there.
  struct Local {
    float m00, m01, m10, m11, det, s;
  };
  Local local(glm::vec2 x0, glm::vec2 q) const {
    const geometry::Viewport vp = ref_.viewport();
    const glm::vec3 s{geometry::px_to_ndc_x(x0.x, vp.width), geometry::px_to_ndc_y(x0.y, vp.height),
                      1.0f};
    Local j{};
    j.m00 = j_.a_ux - q.x * j_.gx;
    j.m01 = j_.a_uy - q.x * j_.gy;
    j.m10 = j_.a_vx - q.y * j_.gx;
    j.m11 = j_.a_vy - q.y * j_.gy;
    j.det = j.m00 * j.m11 - j.m01 * j.m10;
    j.s = s.x * j_.nx + s.y * j_.ny + s.z * j_.nz;
    return j;
  }
  // |det M| / (2·|Σe|·h(±(M11, −M10))): the limit along u; v likewise with (−M01, M00).
  TexelLevels levels_of(const Local& j) const {
    const float scale = std::fabs(j.det) / (2.0f * std::fabs(j.s));
    return {texel_level(kTexelFitTolerance * scale / support(j.m11, -j.m10)),
            texel_level(kTexelFitTolerance * scale / support(-j.m01, j.m00))};
  }
  // h(c): the band's support function, max over its vertices of |x·cx + y·cy| (NaN if any
  // vertex gives NaN: no fit). Each lookup calls it twice, so its eight vertices go four at a
  // time: each lane's value is the scalar expression's, a maximum of them does not depend on
  // their order (none is NaN or −0 there), and lanes past the band's n are masked to +0, which
  // |·| ≥ +0 leaves the maximum.
  float support(float cx, float cy) const {
#if defined(__SSE2__)
    const __m128 x = _mm_set1_ps(cx), y = _mm_set1_ps(cy);
    const __m128 magnitude = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const auto lanes = [&](std::size_t k) {
      const __m128 v = _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(&band_.x[k]), x),
                                  _mm_mul_ps(_mm_loadu_ps(&band_.y[k]), y));
      return _mm_and_ps(_mm_and_ps(v, magnitude), _mm_loadu_ps(&lane_mask_[k]));
    };
    const __m128 a = lanes(0), b = lanes(4);
    if (_mm_movemask_ps(_mm_cmpunord_ps(a, b)) != 0) return std::numeric_limits<float>::quiet_NaN();
    __m128 m = _mm_max_ps(a, b);
    m = _mm_max_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(1, 0, 3, 2)));
    m = _mm_max_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 3, 0, 1)));
    return _mm_cvtss_f32(m);
#else
    float h = 0.0f;
    for (int i = 0; i < band_.n; ++i) {
      const float v = std::fabs(band_.x[static_cast<std::size_t>(i)] * cx +
                                band_.y[static_cast<std::size_t>(i)] * cy);
      if (std::isnan(v)) return v;
      h = std::max(h, v);
    }
    return h;
#endif
  }
  static std::int32_t encode(std::int32_t x, int level) {
    return static_cast<std::int32_t>(x + static_cast<std::int64_t>(level + kBias) * 2 * kRange);
  }
  static double decode(std::int32_t coordinate, int level) {
    return static_cast<double>(coordinate - static_cast<std::int64_t>(level + kBias) * 2 * kRange);
  }
  // floor(v), saturated to [−2^24, 2^24): positions far outside (extrapolation) stay
  // representable beside the level.
  static std::int32_t to_cell(float v) {
    const float f = std::floor(v);
    if (!(f > -static_cast<float>(kRange))) return static_cast<std::int32_t>(-kRange);
    if (!(f < static_cast<float>(kRange))) return static_cast<std::int32_t>(kRange - 1);
    return static_cast<std::int32_t>(f);
  }
  // A centre behind the reference projection's horizon (an extrapolated helper lane's) has no
  // finite position: the screen's edge stands for it, as AAS's saturated centres do.
  static float finite_or_edge(float v) {
    constexpr float big = std::numeric_limits<float>::max();
    if (std::isfinite(v)) return v;
    return v > 0.0f ? big : (v < 0.0f ? -big : 0.0f);
  }
  ReferenceTriangle ref_;
  std::array<glm::vec2, 3> p_;
  TexelBand<float> band_;
  std::array<float, 8> lane_mask_{};  // all bits set for the band's vertices, 0 past them
  Footprint footprint_;
  TexelJacobian<float> j_;
  std::array<double, 4> to_b_{};  // (p − p₀) → (b₁, b₂)
};

}  // namespace blursim::shading
