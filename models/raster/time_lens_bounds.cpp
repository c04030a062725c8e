#include "models/raster/time_lens_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "models/raster/projections.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace blursim::raster {

TimeLensBounds::TimeLensBounds(const geometry::Triangle5D& tri, geometry::Viewport viewport) {
  using detail::box_margin4;
  using detail::F4;
  using detail::load;
  using detail::splat;
  using detail::store;
  using detail::vabs;
  constexpr std::size_t kTimes = kTimeBins + 1, kPadded = detail::Projections<kTimes>::padded;
  // The least and greatest x over the three vertices at lens position b and shutter time j
  // (x_lo[b][j], x_hi[b][j]), and y likewise, four shutter times at a time. A vertex's position
  // at lens position a is q + a·r with q = x / w and r = kx·(w − focus) / w, one division each
  // for all nine lens positions; its rounding, a few ulps of |q| + |r|, is covered by a margin
  // of 1e-5 of that (`size`, the largest over the vertices) beside the boxes' own.
  std::array<std::array<float, kPadded>, kLensBins + 1> x_lo, x_hi, y_lo, y_hi;
  std::array<float, kPadded> size_x{}, size_y{};
  for (auto* a : {&x_lo, &y_lo})
    for (auto& row : *a) row.fill(INFINITY);
  for (auto* a : {&x_hi, &y_hi})
    for (auto& row : *a) row.fill(-INFINITY);
  // NaN sticks, whichever side it is on, to be found below.
  const auto vmin = [](F4 a, F4 b) { return ((a < b) | (a != a)) ? a : b; };
  const auto vmax = [](F4 a, F4 b) { return ((a > b) | (a != a)) ? a : b; };
  const F4 half = splat(0.5f), width = splat(viewport.width), height = splat(viewport.height);
  for (std::size_t i = 0; i < 3; ++i) {
    const glm::vec4 &open = tri.open[i], &close = tri.close[i];
    for (std::size_t j = 0; j < kPadded; j += 4) {
      const F4 t = load(&detail::kShutterTimes[j]);
      const F4 x = splat(open.x) + t * (splat(close.x) - splat(open.x));
      const F4 y = splat(open.y) + t * (splat(close.y) - splat(open.y));
      const F4 w = splat(open.w) + t * (splat(close.w) - splat(open.w));
      const F4 d = w - splat(tri.lens.focus);
      const F4 qx = x / w, rx = splat(tri.lens.kx) * d / w;
      const F4 qy = y / w, ry = splat(tri.lens.ky) * d / w;
      store(&size_x[j], vmax(load(&size_x[j]), (vabs(qx) + vabs(rx)) * half * width));
      store(&size_y[j], vmax(load(&size_y[j]), (vabs(qy) + vabs(ry)) * half * height));
      for (std::size_t b = 0; b <= kLensBins; ++b) {
        const F4 a = splat(detail::kLensPositions[b]);
        const F4 px = ((qx + a * rx) * half + half) * width;
        const F4 py = (half - (qy + a * ry) * half) * height;
        store(&x_lo[b][j], vmin(load(&x_lo[b][j]), px));
        store(&x_hi[b][j], vmax(load(&x_hi[b][j]), px));
        store(&y_lo[b][j], vmin(load(&y_lo[b][j]), py));
        store(&y_hi[b][j], vmax(load(&y_hi[b][j]), py));
      }
    }
  }
  // Cell (k, b) spans times k, k + 1 and lens positions b, b + 1: four time bins at a time,
  // widened by the boxes' margin; an overflow anywhere (or a NaN, which sticks) leaves the cells
  // unusable.
  const F4 zero = splat(0.0f), rel = splat(1e-5f);
  auto finite = zero == zero;
  const auto pair = [&](const auto& a, std::size_t b, std::size_t k, const auto& pick) {
    return pick(pick(load(&a[b][k]), load(&a[b][k + 1])),
                pick(load(&a[b + 1][k]), load(&a[b + 1][k + 1])));
  };
  const auto over_bin = [&](const auto& a, std::size_t k) {
    return vmax(load(&a[k]), load(&a[k + 1]));
  };
  for (std::size_t b = 0; b < kLensBins; ++b)
    for (std::size_t k = 0; k < kTimeBins; k += 4) {
      const std::size_t cell = b * kTimeBins + k;
      const F4 xl = pair(x_lo, b, k, vmin), xh = pair(x_hi, b, k, vmax);
      const F4 yl = pair(y_lo, b, k, vmin), yh = pair(y_hi, b, k, vmax);
      finite =
          finite & (xl - xl == zero) & (xh - xh == zero) & (yl - yl == zero) & (yh - yh == zero);
      const F4 mx = rel * over_bin(size_x, k), my = rel * over_bin(size_y, k);
      store(&x_lo_[cell], xl - (box_margin4(xl) + mx));
      store(&x_hi_[cell], xh + (box_margin4(xh) + mx));
      store(&y_lo_[cell], yl - (box_margin4(yl) + my));
      store(&y_hi_[cell], yh + (box_margin4(yh) + my));
    }
  for (int lane = 0; lane < 4; ++lane)
    if (!finite[lane]) return;
  valid_ = true;
}

void TimeLensBounds::spans(const Cells& lo, const Cells& hi, int a0, int a1, LensByTime* out) {
  std::fill(out, out + (a1 - a0), LensByTime{});
  // Clamped in floats first: an extent far off the range converts to an index just outside it.
  const float first = static_cast<float>(a0) - 1.0f, last = static_cast<float>(a1) + 1.0f;
  for (std::size_t k = 0; k < kTimeBins; ++k) {
    // The time bin's cells, b = 0 … 7.
    std::array<float, kLensBins> l, h;
    for (std::size_t b = 0; b < kLensBins; ++b)
      l[b] = lo[b * kTimeBins + k], h[b] = hi[b * kTimeBins + k];
    // Only the pixels some cell of the time bin reaches: pixel a spans [a, a + 1], so it meets
    // [lo, hi] iff lo <= a + 1 and a <= hi, i.e. ceil(lo) − 1 <= a <= floor(hi).
    const float least = *std::min_element(l.begin(), l.end());
    const float most = *std::max_element(h.begin(), h.end());
    const int from = std::max(a0, static_cast<int>(std::ceil(std::clamp(least, first, last))) - 1);
    const int to = std::min(a1 - 1, static_cast<int>(std::floor(std::clamp(most, first, last))));
#if defined(__SSE2__)
    // The bin's eight cells in two compares of four per pixel; false for NaN, as <= is.
    const __m128 lo0 = _mm_loadu_ps(&l[0]), lo1 = _mm_loadu_ps(&l[4]);
    const __m128 hi0 = _mm_loadu_ps(&h[0]), hi1 = _mm_loadu_ps(&h[4]);
    for (int a = from; a <= to; ++a) {
      const __m128 left = _mm_set1_ps(static_cast<float>(a));
      const __m128 right = _mm_set1_ps(static_cast<float>(a + 1));
      const int low =
          _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo0, right), _mm_cmple_ps(left, hi0)));
      const int high =
          _mm_movemask_ps(_mm_and_ps(_mm_cmple_ps(lo1, right), _mm_cmple_ps(left, hi1)));
      out[a - a0][k] = static_cast<std::uint8_t>(low | (high << 4));
    }
#else
    for (int a = from; a <= to; ++a) {
      const float left = static_cast<float>(a), right = static_cast<float>(a + 1);
      std::uint32_t m = 0;
      for (std::size_t b = 0; b < kLensBins; ++b)
        if (l[b] <= right && left <= h[b]) m |= 1u << b;
      out[a - a0][k] = static_cast<std::uint8_t>(m);
    }
#endif
  }
}

}  // namespace blursim::raster
