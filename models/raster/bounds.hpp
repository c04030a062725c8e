// Conservative screen bounds of a triangle over the shutter and the lens (MODEL.md §3), and the
// per-tile time and lens intervals that let the rasterizer skip samples that cannot be covered.
//
// Why endpoints suffice: with w > 0 over the shutter, x(t)/w(t) of a vertex moving linearly in
// clip space is a Möbius function of t, hence monotonic, and x'/w is linear in the lens u; so a
// vertex's screen position over [t_a, t_b] × [u_a, u_b] lies in the box of its corners, and the
// triangle in the box of its vertices'. A vertex at or behind the near plane at either end breaks
// this: such triangles are bounded by the projection of their hull cut at the near plane.
//
// Edge planes (raster.edge_bounds): over a time bin, each corner position of a vertex (lens u,
// v = ±1) moves along a straight screen segment (a line in homogeneous clip space projects to a
// line), and the lens square maps to the rectangle of the four corners; so the triangle stays in
// the hull of its vertices' 3 × 2 × 4 corner positions at the bin's ends, and any half-plane
// holding those 24 points holds every sample the triangle covers in the bin.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "models/geometry/triangle5d.hpp"

namespace blursim::raster {

// Pixels [x0, x1) × [y0, y1); empty when x0 >= x1 or y0 >= y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// A box in pixel coordinates (floats), before snapping to pixels.
struct ScreenBox {
  float x0, y0, x1, y1;
};

// Float rounding of the projection: every box is widened by this much at each end (pixels,
// relative to the coordinate).
inline float box_margin(float v) {
  return 1e-3f + 1e-5f * std::fabs(v);
}

inline constexpr int kTimeBins = 16;  // per-tile time intervals: the shutter in 16 equal bins
inline constexpr int kLensBins = 8;   // per-tile lens intervals: u and v each in 8 bins on [-1, 1]

// One number per edge (3) and time bin: a coefficient or the constant of the edge planes.
using EdgePlanes = std::array<std::array<float, kTimeBins>, 3>;

class TriangleBounds {
 public:
  // With edge_planes, also the three half-planes per time bin of edge_time_mask.
  TriangleBounds(const geometry::Triangle5D& tri, float near, geometry::Viewport viewport,
                 bool edge_planes = false);

  // Pixels any sample of the triangle may cover, clipped to the viewport.
  const PixelRect& pixels() const { return pixels_; }
  // False when some vertex is at or behind the near plane at a shutter end: the bounds then come
  // from the near-clipped hull and there are no per-tile intervals.
  bool finite() const { return finite_; }

  // Bit k set: samples with time bin k (or lens bin k) may be covered somewhere in the tile.
  // All bits are set when the triangle has no such dimension or no finite bounds; none when its
  // pixels are empty (its bins' boxes are then not computed).
  std::uint32_t time_mask(float px0, float py0, float px1, float py1) const {
    return time_mask_x(px0, px1) & time_mask_y(py0, py1);
  }
  // The time mask is separable, a box overlapping a rectangle iff their x and y extents both
  // overlap: time_mask(x0, y0, x1, y1) = time_mask_x(x0, x1) & time_mask_y(y0, y1). So a tile's
  // per-pixel masks come from one mask per pixel column and one per pixel row.
  std::uint32_t time_mask_x(float px0, float px1) const;
  std::uint32_t time_mask_y(float py0, float py1) const;
  std::uint32_t lens_u_mask(float px0, float px1) const;
  std::uint32_t lens_v_mask(float py0, float py1) const;

  // The time bins in which the triangle may cover a sample in [px0, px1] × [py0, py1] at some
  // lens position, by its edges rather than its boxes: bit k is clear only where one of three
  // half-planes that hold the whole triangle over bin k and the whole lens misses the rectangle
  // (a triangle without motion has the same planes in every bin). All bits are set without
  // finite bounds or unless constructed with edge_planes.
  std::uint32_t edge_time_mask(float px0, float py0, float px1, float py1) const;

  // With motion and defocus, estimates of the share of the samples in the bounds that a pixel's
  // time and lens masks keep and the share its cells (TimeLensBounds) keep, from the widths of
  // the bins' boxes. Along x, a time bin's box spans about the triangle, a sixteenth of its
  // motion and the whole lens shift; a u bin's the triangle, the whole motion and an eighth of
  // the shift; a cell about both less the whole box; each plus the pixel a sample may lie in. Both
  // are 1 without both effects or finite bounds.
  struct CellShares {
    float separable = 1.0f, cells = 1.0f;
  };
  CellShares cell_shares() const;

  static int time_bin(float t) {
    const int k = static_cast<int>(t * kTimeBins);
    return k < 0 ? 0 : (k >= kTimeBins ? kTimeBins - 1 : k);
  }
  static int lens_bin(float u) {
    const int k = static_cast<int>((u + 1.0f) * (0.5f * kLensBins));
    return k < 0 ? 0 : (k >= kLensBins ? kLensBins - 1 : k);
  }

 private:
  ScreenBox box(float t0, float t1, float u0, float u1, float v0, float v1) const;
  ScreenBox near_clipped_box(float near) const;
  static PixelRect snap(const ScreenBox& b, int vw, int vh);

  // The bins' extents along one axis, [lo[k], hi[k]] for bin k, apart so that several bins are
  // compared at once.
  template <std::size_t N>
  struct Extents {
    std::array<float, N> lo, hi;  // set by the constructor where finite() (and only read there)
  };
  // Bit k set iff bin k's extent overlaps [a0, a1] (both ends included).
  template <std::size_t N>
  static std::uint32_t overlapping(const Extents<N>& e, float a0, float a1);

  const geometry::Triangle5D& tri_;
  geometry::Viewport viewport_;
  bool finite_ = false;
  PixelRect pixels_;
  Extents<kTimeBins> time_x_, time_y_;  // the time bins' boxes
  Extents<kLensBins> u_x_;              // x extents per u bin (all t, all v)
  Extents<kLensBins> v_y_;              // y extents per v bin (all t, all u)
  // Per edge e and time bin k: every point the triangle reaches in bin k has
  // plane_x_·x + plane_y_·y <= plane_c_ (pixels); a bin without a plane has 0, 0, +inf.
  bool edges_ = false;
  EdgePlanes plane_x_, plane_y_, plane_c_;  // set (and read) only where edges_
};

}  // namespace blursim::raster
