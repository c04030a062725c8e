// The concentric map's sine and cosine without the C library (internal to shape_warp and its
// vectorised twin): a Taylor series on [−π/4, π/4] and a rounding check, so that the floats the
// map returns are exactly those of the library's double sin and cos (MODEL.md §1's warp).
//
// Why it is exact: the series agrees with the true sin and cos within a few ulp of double, with
// or without fused multiply-adds, and so does the library (glibc: under 1 ulp); with the products
// by r both results are within 2^-49 of each other, relative. Rounding to float then gives the
// same float unless a float's rounding boundary lies between them: round_to_float_surely refuses
// a double when any double within 2^-44 of it rounds differently (about once in 2^19
// coordinates), and the caller then takes the library's value.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>

namespace blursim::raster::concentric {

inline constexpr double quarter_pi = 0.25 * std::numbers::pi;
inline constexpr double half_pi_hi = 2.0 * quarter_pi;          // π/2 rounded to double
inline constexpr double half_pi_lo = 6.123233995736766036e-17;  // π/2 − half_pi_hi
inline constexpr double float_margin = 0x1p-44;

// 1/k! with the series' signs, highest power first: sin x = x + x·z·S(z), cos x = 1 + z·C(z) with
// z = x², S and C by Horner's rule over these. The first terms left out, x^17/17! and x^18/18!,
// are below 2^-54 of the result for |x| ≤ π/4.
inline constexpr double sin_coefficients[] = {
    -1.0 / 1307674368000.0, 1.0 / 6227020800.0, -1.0 / 39916800.0, 1.0 / 362880.0,
    -1.0 / 5040.0,          1.0 / 120.0,        -1.0 / 6.0};
inline constexpr double cos_coefficients[] = {
    1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600.0, -1.0 / 3628800.0,
    1.0 / 40320.0,          -1.0 / 720.0,         1.0 / 24.0,        -0.5};

// d rounded to float, when every double within float_margin of it (relative) rounds the same.
inline bool round_to_float_surely(double d, float& out) {
  const double margin = std::abs(d) * float_margin;
  const float f = static_cast<float>(d);
  if (static_cast<float>(d - margin) != f || static_cast<float>(d + margin) != f) return false;
  out = f;
  return true;
}

// The concentric map of n points (n a multiple of 4), four at a time in AVX2 doubles with fused
// multiply-adds (which change the doubles, not the floats the check lets through): the floats
// glm::vec2(concentric_disk({xu[i], xv[i]})) gives (concentric_disk_avx2.cpp). Call only at the
// avx2 level or above (models/common/isa.hpp), which includes FMA.
void disks_avx2_fma(const float* xu, const float* xv, std::size_t n, float* u, float* v);

}  // namespace blursim::raster::concentric
