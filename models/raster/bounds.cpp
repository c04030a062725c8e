#include "models/raster/bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "models/raster/projections.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace blursim::raster {
using namespace detail;  // NOLINT(google-build-using-namespace): this file's own helpers
namespace {

// Vertex p seen from each lens position a of kLensPositions: x from (a, ·), y from (·, a), in
// x_lo and y_lo.
void lens_projections(const glm::vec4& p, const geometry::LensShear& lens,
                      geometry::Viewport viewport, Projections<kLensBins + 1>& out) {
  const F4 half = splat(0.5f), width = splat(viewport.width), height = splat(viewport.height);
  const F4 x = splat(p.x), y = splat(p.y), w = splat(p.w), d = splat(p.w - lens.focus);
  for (std::size_t j = 0; j < Projections<kLensBins + 1>::padded; j += 4) {
    const F4 a = load(&kLensPositions[j]);
    store(&out.x_lo[j], ((x + a * splat(lens.kx) * d) / w * half + half) * width);
    store(&out.y_lo[j], (half - (y + a * splat(lens.ky) * d) / w * half) * height);
  }
}

// The three half-planes of every time bin k, four bins at a time, from the vertices' positions
// at its ends, at[i] at k and k + `step` (0: one time for all bins). The normals are the
// triangle's through the centroids of each vertex's corners; each plane's constant is the largest
// value over the 24 corners, so the plane holds them whatever the normal. The corners' x and y
// are separable (x from u, y from v), so the largest over a vertex's four corners at one time is
// max(n.x·x_lo, n.x·x_hi) + max(n.y·y_lo, n.y·y_hi). The margin covers the float rounding of the
// corners, of the coverage test and of the planes' evaluation (some 1e-7 of the coordinates'
// size each; a thousand times that, plus twice the boxes' own 1e-3 px, scaled by |n|).
// False (no planes) when the positions overflow.
bool edge_planes_of(const std::array<Projections<kTimeBins + 1>, 3>& at, std::size_t step,
                    EdgePlanes& plane_x, EdgePlanes& plane_y, EdgePlanes& plane_c) {
  float extent = 0.0f;
  for (const auto& a : at)
    for (std::size_t j = 0; j <= kTimeBins; ++j)
      extent = std::max({extent, std::fabs(a.x_lo[j]), std::fabs(a.x_hi[j]), std::fabs(a.y_lo[j]),
                         std::fabs(a.y_hi[j])});
  if (!(extent < 1e30f)) return false;
  const F4 quarter = splat(0.25f), zero = splat(0.0f);
  const F4 margin = splat(2e-3f + 1e-4f * extent);
  const auto vmax = [](F4 a, F4 b) { return a > b ? a : b; };
  for (std::size_t k = 0; k < kTimeBins; k += 4) {
    F4 cx[3], cy[3];
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& a = at[i];
      cx[i] = (load(&a.x_lo[k]) + load(&a.x_hi[k]) + load(&a.x_lo[k + step]) +
               load(&a.x_hi[k + step])) *
              quarter;
      cy[i] = (load(&a.y_lo[k]) + load(&a.y_hi[k]) + load(&a.y_lo[k + step]) +
               load(&a.y_hi[k + step])) *
              quarter;
    }
    for (std::size_t e = 0; e < 3; ++e) {
      const std::size_t a = (e + 1) % 3, b = (e + 2) % 3;
      F4 nx = cy[b] - cy[a], ny = cx[a] - cx[b];
      // Outward: away from the third vertex.
      const auto inward = nx * (cx[e] - cx[a]) + ny * (cy[e] - cy[a]) > zero;
      nx = inward ? -nx : nx;
      ny = inward ? -ny : ny;
      F4 c = splat(-INFINITY);
      for (std::size_t i = 0; i < 3; ++i)
        for (const std::size_t j : {k, k + step}) {
          const auto& v = at[i];
          c = vmax(c, vmax(nx * load(&v.x_lo[j]), nx * load(&v.x_hi[j])) +
                          vmax(ny * load(&v.y_lo[j]), ny * load(&v.y_hi[j])));
        }
      c = c + margin * (vabs(nx) + vabs(ny));
      store(&plane_x[e][k], nx);
      store(&plane_y[e][k], ny);
      store(&plane_c[e][k], c);
    }
  }
  return true;
}

}  // namespace

template <std::size_t N>
std::uint32_t TriangleBounds::overlapping(const Extents<N>& e, float a0, float a1) {
  static_assert(N % 4 == 0);
  std::uint32_t m = 0;
#if defined(__SSE2__)
  // Four bins per compare; _mm_cmple_ps is false for NaN, as <= is.
  const __m128 lo_limit = _mm_set1_ps(a1), hi_limit = _mm_set1_ps(a0);
  for (std::size_t k = 0; k < N; k += 4) {
    const __m128 hit = _mm_and_ps(_mm_cmple_ps(_mm_loadu_ps(&e.lo[k]), lo_limit),
                                  _mm_cmple_ps(hi_limit, _mm_loadu_ps(&e.hi[k])));
    m |= static_cast<std::uint32_t>(_mm_movemask_ps(hit)) << k;
  }
#else
  for (std::size_t k = 0; k < N; ++k)
    if (e.lo[k] <= a1 && a0 <= e.hi[k]) m |= 1u << k;
#endif
  return m;
}

TriangleBounds::TriangleBounds(const geometry::Triangle5D& tri, float near,
                               geometry::Viewport viewport, bool edge_planes)
    : tri_(tri), viewport_(viewport) {
  const int vw = static_cast<int>(viewport.width), vh = static_cast<int>(viewport.height);
  finite_ = true;
  for (int i = 0; i < 3; ++i) {
    const float wa = tri.vertex_at(i, 0.0f).w, wb = tri.vertex_at(i, 1.0f).w;
    if (!(wa > near) || !(wb > near)) finite_ = false;
  }
  // With motion, the vertices' positions at the time bins' ends (four shutter times at a time,
  // projections_at, box()'s expressions lane for lane) give the time bins' boxes below and, at
  // the shutter's ends, the whole box: the values box() folds, so the same box.
  const float lens_lo = tri.defocused ? -1.0f : 0.0f, lens_hi = tri.defocused ? 1.0f : 0.0f;
  std::array<Projections<kTimeBins + 1>, 3> at;
  ScreenBox all;
  if (finite_ && tri.moves) {
    for (std::size_t i = 0; i < 3; ++i) {
      projections_at<kTimeBins + 1>(tri_.open[i], tri_.close[i], kShutterTimes, lens_lo, lens_hi,
                                    tri_.lens, viewport_, at[i]);
    }
    all = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const auto& a : at)
      for (const std::size_t j : {std::size_t{0}, std::size_t{kTimeBins}}) {
        for (const float x : {a.x_lo[j], a.x_hi[j]})
          all.x0 = std::min(all.x0, x), all.x1 = std::max(all.x1, x);
        for (const float y : {a.y_lo[j], a.y_hi[j]})
          all.y0 = std::min(all.y0, y), all.y1 = std::max(all.y1, y);
      }
    all.x0 -= box_margin(all.x0);
    all.y0 -= box_margin(all.y0);
    all.x1 += box_margin(all.x1);
    all.y1 += box_margin(all.y1);
  } else {
    all = finite_ ? box(0.0f, 1.0f, -1.0f, 1.0f, -1.0f, 1.0f) : near_clipped_box(near);
  }
  pixels_ = snap(all, vw, vh);
  if (!std::isfinite(all.x0) || !std::isfinite(all.x1) || !std::isfinite(all.y0) ||
      !std::isfinite(all.y1))
    finite_ = false;  // overflow: the whole viewport, no intervals
  if (!finite_) return;
  if (pixels_.empty()) {
    // Nothing in the viewport (a third of citadel's triangles): the bins' boxes, which no tile
    // will ask for, are left empty, so that every mask of a dimension the triangle has is clear.
    for (auto* e : {&time_x_, &time_y_}) e->lo.fill(INFINITY), e->hi.fill(-INFINITY);
    for (auto* e : {&u_x_, &v_y_}) e->lo.fill(INFINITY), e->hi.fill(-INFINITY);
    return;
  }
  // The bins' boxes share their ends: the projections at the kTimeBins + 1 shutter times and the
  // kLensBins + 1 lens positions are each computed once, with box()'s expressions, and then
  // bounded per bin. Min and max over the same values in another order can differ only in the
  // sign of a zero, which the margin removes (and a NaN, which neither ever keeps).
  // Four bins at a time: the least and greatest of their ends' positions as std::min and
  // std::max fold them (an accumulator replaced only by a value beyond it), then widened by
  // box_margin's expression.
  const auto lower = [](F4 acc, F4 v) { return v < acc ? v : acc; };
  const auto upper = [](F4 acc, F4 v) { return acc < v ? v : acc; };
  const auto widen = [](F4 lo, F4 hi, float* lo_out, float* hi_out) {
    store(lo_out, lo - box_margin4(lo));
    store(hi_out, hi + box_margin4(hi));
  };
  // Without motion the time masks keep every bin (time_mask), and without defocus the lens masks
  // every lens bin, so those boxes are only computed for the dimensions the triangle has.
  // Time bin k spans times k and k + 1 of kTimeBins + 1.
  time_x_.lo.fill(INFINITY), time_y_.lo.fill(INFINITY);
  time_x_.hi.fill(-INFINITY), time_y_.hi.fill(-INFINITY);
  if (tri.moves) {
    for (std::size_t k = 0; k < kTimeBins; k += 4) {
      F4 x0 = splat(INFINITY), x1 = splat(-INFINITY), y0 = x0, y1 = x1;
      for (const auto& a : at)
        for (const std::size_t j : {k, k + 1})
          for (const F4 x : {load(&a.x_lo[j]), load(&a.x_hi[j])})
            x0 = lower(x0, x), x1 = upper(x1, x);
      for (const auto& a : at)
        for (const std::size_t j : {k, k + 1})
          for (const F4 y : {load(&a.y_lo[j]), load(&a.y_hi[j])})
            y0 = lower(y0, y), y1 = upper(y1, y);
      widen(x0, x1, &time_x_.lo[k], &time_x_.hi[k]);
      widen(y0, y1, &time_y_.lo[k], &time_y_.hi[k]);
    }
    if (edge_planes) edges_ = edge_planes_of(at, 1, plane_x_, plane_y_, plane_c_);
  }
  // Lens bin k spans positions k and k + 1 of kLensBins + 1 on [-1, 1], over the whole shutter;
  // the u bins keep only x extents and the v bins only y, as their masks read.
  u_x_.lo.fill(INFINITY), v_y_.lo.fill(INFINITY);
  u_x_.hi.fill(-INFINITY), v_y_.hi.fill(-INFINITY);
  if (tri.defocused) {
    std::array<Projections<kLensBins + 1>, 6> lens_at;
    for (std::size_t i = 0; i < 3; ++i)
      for (const std::size_t t : {0u, 1u})
        lens_projections(tri.vertex_at(static_cast<int>(i), static_cast<float>(t)), tri_.lens,
                         viewport_, lens_at[2 * i + t]);
    for (std::size_t k = 0; k < kLensBins; k += 4) {
      F4 x0 = splat(INFINITY), x1 = splat(-INFINITY), y0 = x0, y1 = x1;
      for (const auto& a : lens_at)
        for (const std::size_t j : {k, k + 1}) {
          const F4 x = load(&a.x_lo[j]), y = load(&a.y_lo[j]);
          x0 = lower(x0, x), x1 = upper(x1, x), y0 = lower(y0, y), y1 = upper(y1, y);
        }
      widen(x0, x1, &u_x_.lo[k], &u_x_.hi[k]);
      widen(y0, y1, &v_y_.lo[k], &v_y_.hi[k]);
    }
  }
  if (edge_planes && !tri.moves) {
    // One time, t_fixed, for every bin: the planes of its lens corners.
    std::array<float, Projections<kTimeBins + 1>::padded> times;
    times.fill(tri_.t_fixed);
    for (std::size_t i = 0; i < 3; ++i) {
      projections_at<kTimeBins + 1>(tri_.open[i], tri_.close[i], times, lens_lo, lens_hi, tri_.lens,
                                    viewport_, at[i]);
    }
    edges_ = edge_planes_of(at, 0, plane_x_, plane_y_, plane_c_);
  }
}

std::uint32_t TriangleBounds::edge_time_mask(float px0, float py0, float px1, float py1) const {
  if (!edges_) return (1u << kTimeBins) - 1;  // also for bounds that are not finite
  std::uint32_t m = 0;
  for (std::size_t k = 0; k < kTimeBins; ++k) {
    bool reach = true;
    for (std::size_t e = 0; e < 3; ++e) {
      // The rectangle's corner furthest inside the half-plane.
      const float nx = plane_x_[e][k], ny = plane_y_[e][k];
      const float low = nx * (nx > 0.0f ? px0 : px1) + ny * (ny > 0.0f ? py0 : py1);
      reach = reach && low <= plane_c_[e][k];
    }
    m |= static_cast<std::uint32_t>(reach) << k;
  }
  return m;
}

PixelRect TriangleBounds::snap(const ScreenBox& b, int vw, int vh) {
  // Sample positions are pixel + [0, 1): pixel i can hold samples in [i, i + 1).
  const auto clampi = [](float v, int lo, int hi) {
    return static_cast<int>(std::clamp(v, static_cast<float>(lo), static_cast<float>(hi)));
  };
  if (!std::isfinite(b.x0) || !std::isfinite(b.x1) || !std::isfinite(b.y0) || !std::isfinite(b.y1))
    return {0, 0, vw, vh};
  return {clampi(std::floor(b.x0), 0, vw), clampi(std::floor(b.y0), 0, vh),
          clampi(std::floor(b.x1) + 1.0f, 0, vw), clampi(std::floor(b.y1) + 1.0f, 0, vh)};
}

// A triangle with a vertex at or behind the near plane: every point it covers over the shutter
// and the lens is a convex combination of the 6 clip positions (3 vertices × 2 shutter ends)
// sheared to the 4 lens corners, so the visible part lies in the hull of those 24 points cut by
// w ≥ near. That cut hull is spanned by the points with w ≥ near and the crossings of w = near
// on the segments between any two points: their projections bound the triangle.
ScreenBox TriangleBounds::near_clipped_box(float near) const {
  std::array<glm::vec4, 24> pts;
  int n = 0;
  const float t_ends[2] = {tri_.moves ? 0.0f : tri_.t_fixed, tri_.moves ? 1.0f : tri_.t_fixed};
  for (int i = 0; i < 3; ++i)
    for (float t : t_ends) {
      const glm::vec4 p = tri_.vertex_at(i, t);
      const float d = p.w - tri_.lens.focus;
      for (float u : {-1.0f, 1.0f})
        for (float v : {-1.0f, 1.0f}) {
          const float su = tri_.defocused ? u : 0.0f, sv = tri_.defocused ? v : 0.0f;
          pts[static_cast<std::size_t>(n++)] =
              glm::vec4(p.x + su * tri_.lens.kx * d, p.y + sv * tri_.lens.ky * d, p.z, p.w);
        }
    }
  ScreenBox b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  auto add = [&](const glm::vec4& p) {
    const float x = geometry::ndc_to_px_x(p.x / p.w, viewport_.width);
    const float y = geometry::ndc_to_px_y(p.y / p.w, viewport_.height);
    b.x0 = std::min(b.x0, x);
    b.x1 = std::max(b.x1, x);
    b.y0 = std::min(b.y0, y);
    b.y1 = std::max(b.y1, y);
  };
  for (int i = 0; i < n; ++i) {
    const glm::vec4& a = pts[static_cast<std::size_t>(i)];
    if (a.w >= near) add(a);
    for (int j = i + 1; j < n; ++j) {
      const glm::vec4& c = pts[static_cast<std::size_t>(j)];
      if ((a.w < near) == (c.w < near)) continue;
      const float s = (near - a.w) / (c.w - a.w);
      glm::vec4 q = a + s * (c - a);
      q.w = near;  // exactly on the plane, whatever the rounding of s
      add(q);
    }
  }
  if (!(b.x0 <= b.x1)) return b;  // nothing in front: an empty (infinite) box, snapped to all
  b.x0 -= box_margin(b.x0) + 1e-3f * std::fabs(b.x1 - b.x0);
  b.y0 -= box_margin(b.y0) + 1e-3f * std::fabs(b.y1 - b.y0);
  b.x1 += box_margin(b.x1) + 1e-3f * std::fabs(b.x1 - b.x0);
  b.y1 += box_margin(b.y1) + 1e-3f * std::fabs(b.y1 - b.y0);
  return b;
}

ScreenBox TriangleBounds::box(float t0, float t1, float u0, float u1, float v0, float v1) const {
  if (!tri_.moves) t0 = t1 = tri_.t_fixed;
  if (!tri_.defocused) u0 = u1 = v0 = v1 = 0.0f;
  ScreenBox b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < 3; ++i)
    for (float t : {t0, t1}) {
      const glm::vec4 p = tri_.vertex_at(i, t);
      const float d = p.w - tri_.lens.focus;
      for (float u : {u0, u1}) {
        const float x = geometry::ndc_to_px_x((p.x + u * tri_.lens.kx * d) / p.w, viewport_.width);
        b.x0 = std::min(b.x0, x);
        b.x1 = std::max(b.x1, x);
      }
      for (float v : {v0, v1}) {
        const float y = geometry::ndc_to_px_y((p.y + v * tri_.lens.ky * d) / p.w, viewport_.height);
        b.y0 = std::min(b.y0, y);
        b.y1 = std::max(b.y1, y);
      }
    }
  b.x0 -= box_margin(b.x0);
  b.y0 -= box_margin(b.y0);
  b.x1 += box_margin(b.x1);
  b.y1 += box_margin(b.y1);
  return b;
}

TriangleBounds::CellShares TriangleBounds::cell_shares() const {
  if (!finite_ || !tri_.moves || !tri_.defocused) return {};
  // Per axis: the mean widths of the time bins' and the lens bins' boxes and the whole box's,
  // and the share of the whole that each keeps, and a cell.
  const auto shares = [](const auto& time, const auto& lens) {
    float t = 0.0f, l = 0.0f, lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < kTimeBins; ++k) {
      t += time.hi[k] - time.lo[k];
      lo = std::min(lo, time.lo[k]);
      hi = std::max(hi, time.hi[k]);
    }
    for (std::size_t k = 0; k < kLensBins; ++k) l += lens.hi[k] - lens.lo[k];
    t = t / kTimeBins + 1.0f, l = l / kLensBins + 1.0f;
    const float whole = hi - lo + 1.0f, cell = std::max(1.0f, t + l - whole);
    return CellShares{std::min(1.0f, t / whole) * std::min(1.0f, l / whole),
                      std::min(1.0f, cell / whole)};
  };
  const CellShares x = shares(time_x_, u_x_), y = shares(time_y_, v_y_);
  const CellShares xy{x.separable * y.separable, x.cells * y.cells};
  return std::isfinite(xy.separable) && std::isfinite(xy.cells) ? xy : CellShares{};
}

std::uint32_t TriangleBounds::time_mask_x(float px0, float px1) const {
  return finite_ && tri_.moves ? overlapping(time_x_, px0, px1) : (1u << kTimeBins) - 1;
}

std::uint32_t TriangleBounds::time_mask_y(float py0, float py1) const {
  return finite_ && tri_.moves ? overlapping(time_y_, py0, py1) : (1u << kTimeBins) - 1;
}

std::uint32_t TriangleBounds::lens_u_mask(float px0, float px1) const {
  return finite_ && tri_.defocused ? overlapping(u_x_, px0, px1) : (1u << kLensBins) - 1;
}

std::uint32_t TriangleBounds::lens_v_mask(float py0, float py1) const {
  return finite_ && tri_.defocused ? overlapping(v_y_, py0, py1) : (1u << kLensBins) - 1;
}

}  // namespace blursim::raster
