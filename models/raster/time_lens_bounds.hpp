// Per time bin and lens bin screen extents of a triangle with motion and defocus (MODEL.md §3,
// host culling): where a per-pixel time mask and lens mask, each taken over all of the other
// dimension, keep nearly every bin of a blurred triangle, these keep for each time bin only the
// lens bins whose shifted triangle can reach the pixel.
//
// Why the cells' corners suffice: a vertex's screen x is (X(t) + u·kx·(W(t) − focus)) / W(t),
// linear in u for a fixed t and, for a fixed u, a Möbius function of t (hence monotonic) while
// W > 0; so over [t_k, t_k+1] × [u_l, u_l+1] its extremes lie at the four corners, and the
// triangle (the hull of its vertices at any one time and lens position) lies within the extremes
// of its vertices'. x does not depend on v nor y on u, so x extents are kept per (time bin, u
// bin) and y extents per (time bin, v bin).
#pragma once

#include <array>
#include <cstdint>

#include "models/geometry/triangle5d.hpp"
#include "models/raster/bounds.hpp"

namespace blursim::raster {

// Per time bin k, bit b of [k]: lens bin b (u for a pixel column, v for a pixel row) may be
// covered in time bin k.
using LensByTime = std::array<std::uint8_t, kTimeBins>;
static_assert(kLensBins == 8, "a lens bin per bit of a byte");

class TimeLensBounds {
 public:
  // For a triangle with finite bounds (TriangleBounds::finite: every vertex in front of the near
  // plane at both shutter ends).
  TimeLensBounds(const geometry::Triangle5D& tri, geometry::Viewport viewport);

  // False when some projection overflowed: the cells then bound nothing and must not be used.
  bool valid() const { return valid_; }

  // For each pixel column x in [x0, x1), out[x − x0]: bit b of [k] is set iff cell (k, u bin b)
  // reaches the column [x, x + 1] (ends included); likewise per pixel row y and v bin for rows().
  // Only the pixels some cell of a time bin reaches are compared with that bin's cells.
  void columns(int x0, int x1, LensByTime* out) const { spans(x_lo_, x_hi_, x0, x1, out); }
  void rows(int y0, int y1, LensByTime* out) const { spans(y_lo_, y_hi_, y0, y1, out); }

 private:
  static constexpr std::size_t kCells = std::size_t{kTimeBins} * kLensBins;
  using Cells = std::array<float, kCells>;  // cell (k, b) at b · kTimeBins + k
  static void spans(const Cells& lo, const Cells& hi, int a0, int a1, LensByTime* out);

  bool valid_ = false;
  Cells x_lo_, x_hi_, y_lo_, y_hi_;  // all set where valid_ (and only read there)
};

}  // namespace blursim::raster
