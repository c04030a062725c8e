// The concentric map four points at a time (AVX2 doubles, fused multiply-adds), with no branch
// per point: both of the map's halves are computed and blended, then the series of
// concentric_series.hpp. A point whose rounding the series cannot vouch for, and the centre, take
// the scalar library path.
#include <immintrin.h>

#include <glm/vec2.hpp>

#include "models/raster/concentric_series.hpp"
#include "models/raster/shape_warp.hpp"

namespace blursim::raster::concentric {

namespace {

// Horner's rule over the coefficients, one rounding a step.
template <std::size_t N>
__attribute__((target("avx2,fma"))) inline __m256d horner(const double (&k)[N], __m256d z) {
  __m256d acc = _mm256_set1_pd(k[0]);
  for (std::size_t i = 1; i < N; ++i) acc = _mm256_fmadd_pd(acc, z, _mm256_set1_pd(k[i]));
  return acc;
}

// Lanes whose double rounds to float the same throughout float_margin of it (bit i for lane i);
// `out` holds every lane's rounding.
__attribute__((target("avx2,fma"))) inline int round_surely(__m256d d, __m128& out) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d margin = _mm256_mul_pd(_mm256_andnot_pd(sign, d), _mm256_set1_pd(float_margin));
  out = _mm256_cvtpd_ps(d);
  const __m128 low = _mm256_cvtpd_ps(_mm256_sub_pd(d, margin));
  const __m128 high = _mm256_cvtpd_ps(_mm256_add_pd(d, margin));
  return _mm_movemask_ps(_mm_and_ps(_mm_cmpeq_ps(low, out), _mm_cmpeq_ps(high, out)));
}

}  // namespace

__attribute__((target("avx2,fma"))) void disks_avx2_fma(const float* xu, const float* xv,
                                                        std::size_t n, float* u, float* v) {
  const __m256d one = _mm256_set1_pd(1.0), two = _mm256_set1_pd(2.0);
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d qp = _mm256_set1_pd(quarter_pi), two_qp = _mm256_set1_pd(2.0 * quarter_pi);
  for (std::size_t i = 0; i < n; i += 4) {
    const __m256d a = _mm256_sub_pd(_mm256_mul_pd(two, _mm256_cvtps_pd(_mm_loadu_ps(xu + i))), one);
    const __m256d b = _mm256_sub_pd(_mm256_mul_pd(two, _mm256_cvtps_pd(_mm_loadu_ps(xv + i))), one);
    // |a| > |b|: r = a, φ = (π/4)·(b/a); else r = b, φ = 2·(π/4) − (π/4)·(a/b) (shape_warp.cpp).
    const __m256d first =
        _mm256_cmp_pd(_mm256_andnot_pd(sign, a), _mm256_andnot_pd(sign, b), _CMP_GT_OQ);
    const __m256d r = _mm256_blendv_pd(b, a, first);
    const __m256d ratio = _mm256_mul_pd(qp, _mm256_div_pd(_mm256_blendv_pd(a, b, first), r));
    const __m256d phi = _mm256_blendv_pd(_mm256_sub_pd(two_qp, ratio), ratio, first);
    // The second half's angle reduced by π/2 into [−π/4, π/4].
    const __m256d x = _mm256_blendv_pd(
        _mm256_sub_pd(_mm256_sub_pd(phi, _mm256_set1_pd(half_pi_hi)), _mm256_set1_pd(half_pi_lo)),
        phi, first);
    const __m256d z = _mm256_mul_pd(x, x);
    const __m256d sin_x = _mm256_fmadd_pd(_mm256_mul_pd(x, z), horner(sin_coefficients, z), x);
    const __m256d cos_x = _mm256_fmadd_pd(z, horner(cos_coefficients, z), one);
    // cos φ, sin φ: (cos x, sin x) in the first half, (−sin x, cos x) in the second.
    const __m256d cos_phi = _mm256_blendv_pd(_mm256_xor_pd(sin_x, sign), cos_x, first);
    const __m256d sin_phi = _mm256_blendv_pd(cos_x, sin_x, first);
    __m128 fu, fv;
    // The centre (r = 0) gives 0·NaN here, which no rounding vouches for.
    const int sure =
        round_surely(_mm256_mul_pd(r, cos_phi), fu) & round_surely(_mm256_mul_pd(r, sin_phi), fv);
    _mm_storeu_ps(u + i, fu);
    _mm_storeu_ps(v + i, fv);
    if (sure == 0xF) continue;
    for (std::size_t k = 0; k < 4; ++k) {
      if (sure & (1 << k)) continue;
      const glm::vec2 p(concentric_disk(glm::dvec2(xu[i + k], xv[i + k])));
      u[i + k] = p.x;
      v[i + k] = p.y;
    }
  }
}

}  // namespace blursim::raster::concentric
