// The shaders' arithmetic written once as templates over the scalar (MODEL.md §4.1): float (and
// double inside the pattern) is what renders; CountedFloat (models/common/counted_float.hpp)
// runs the same text to count the operations each program does (shader_cost.hpp). Unqualified
// calls find std:: for float and double and the counting overloads by ADL.
#pragma once

#include <cmath>
#include <numbers>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace blursim::shaders::math {

template <class T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <class T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

// (a.x·b.x + a.y·b.y) + a.z·b.z, glm::dot's order.
template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  const Vec3<T> p = a * b;
  return p.x + p.y + p.z;
}

template <class T>
T larger(T a, T b) {
  return a < b ? b : a;
}

// v / |v|, or `fallback` when v is zero, denormal-small or not finite; scaled by its largest
// component first, so that huge vectors do not overflow the dot product.
template <class T>
Vec3<T> normalize_or(const Vec3<T>& v, const Vec3<T>& fallback) {
  using std::fabs, std::isfinite, std::sqrt;
  if (!isfinite(v.x) || !isfinite(v.y) || !isfinite(v.z)) return fallback;
  const T m = larger(larger(fabs(v.x), fabs(v.y)), fabs(v.z));
  if (!(m >= T(1.0e-30f))) return fallback;
  const Vec3<T> s = v / m;
  return s / sqrt(dot(s, s));
}

// ambient + light.color × max(0, n̂·l̂).
template <class T>
Vec3<T> lambert_irradiance(const Vec3<T>& normal, const Vec3<T>& direction_to_light,
                           const Vec3<T>& color, const Vec3<T>& ambient) {
  const Vec3<T> fallback(T(0.0f), T(0.0f), T(1.0f));
  const Vec3<T> n = normalize_or(normal, fallback);
  const Vec3<T> l = normalize_or(direction_to_light, fallback);
  return ambient + color * larger(T(0.0f), dot(n, l));
}

template <class D>
D finite_or_zero(D v) {
  using std::isfinite;
  return isfinite(v) ? v : D(0.0f);
}

// sin(x)/x, with its Taylor series near 0.
template <class D>
D sinc(D x) {
  using std::fabs, std::sin;
  if (fabs(x) < D(1.0e-4)) {
    const D x2 = x * x;
    return D(1.0f) - x2 / D(6.0f) + x2 * x2 / D(120.0f);
  }
  return sin(x) / x;
}

// sin(2π·f·c) with the phase f·c reduced to [0, 1).
template <class D>
D sine_cycles(D c, D f) {
  using std::floor, std::isfinite, std::sin;
  const D phase = f * c;
  if (!isfinite(phase)) return D(0.0f);
  return sin(D(2.0 * std::numbers::pi) * (phase - floor(phase)));
}

// The box average of sin(2πfs) over [c ± Δ/2], as a factor of sin(2πfc).
template <class D>
D box_factor(D extent, D f) {
  using std::fabs, std::isinf, std::isnan;
  const D x = D(std::numbers::pi) * f * fabs(extent);
  if (isnan(x)) return D(1.0f);  // NaN extent: treated as zero
  if (isinf(x)) return D(0.0f);  // infinite footprint: the mean
  return sinc(x);
}

// The footprint rectangle (Δu, Δv) of the derivative vectors (pattern.hpp).
template <class T>
Vec2<T> pattern_footprint(const Vec2<T>& duv_dx, const Vec2<T>& duv_dy) {
  using std::fabs;
  return {fabs(duv_dx.x) + fabs(duv_dy.x), fabs(duv_dx.y) + fabs(duv_dy.y)};
}

// The pattern at uv given its frequency f (finite_or_zero of the material's) and its footprint's
// two box factors (box_factor of Δu and of Δv), in the precision D.
template <class D, class T>
T pattern_with_box_factors(const Vec2<T>& uv, D f, D box_u, D box_v) {
  const D su = sine_cycles(finite_or_zero(D(uv.x)), f) * box_u;
  const D sv = sine_cycles(finite_or_zero(D(uv.y)), f) * box_v;
  return T(D(0.5f) + D(0.5f) * su * sv);
}

// The exact average of the pattern over [u ± Δu/2] × [v ± Δv/2], in the precision D.
template <class D, class T>
T pattern_box_filtered(const Vec2<T>& uv, const Vec2<T>& footprint, T frequency) {
  const D f = finite_or_zero(D(frequency));
  return pattern_with_box_factors<D>(uv, f, box_factor(D(footprint.x), f),
                                     box_factor(D(footprint.y), f));
}

}  // namespace blursim::shaders::math
