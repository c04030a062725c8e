#include "models/raster/shape_warp.hpp"

#include "models/common/errors.hpp"
#include "models/common/isa.hpp"
#include "models/raster/concentric_series.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace blursim::raster {

namespace {

// The largest float below 1: where a warped value that rounds up to 1 is put back.
constexpr float below_one = 0x1.fffffep-1f;

double clamp_taper(double taper, double max_taper) {
  if (!(taper > 0.0)) return 0.0;  // also NaN
  return std::min(taper, max_taper);
}

// ---- Trapezoid shutter with ramps of length τ (MODEL.md §1). Normaliser Z = 1 − τ.

double trapezoid_cdf(double t, double tau) {
  const double z = 1.0 - tau;
  t = std::clamp(t, 0.0, 1.0);
  if (t < tau) return t * t / (2.0 * tau * z);
  if (t <= 1.0 - tau) return (t - 0.5 * tau) / z;
  const double s = 1.0 - t;
  return 1.0 - s * s / (2.0 * tau * z);
}

// The inverse of trapezoid_cdf in closed form: c = xi·Z is the unnormalised mass below t; the
// ramps hold τ/2 each, so c < τ/2 solves t²/(2τ) = c, the flat part t − τ/2 = c, and the falling
// ramp (1−t)²/(2τ) = Z − c.
double trapezoid_inverse_cdf(double xi, double tau) {
  const double z = 1.0 - tau;
  const double c = std::clamp(xi, 0.0, 1.0) * z;
  if (c < 0.5 * tau) return std::sqrt(2.0 * tau * c);
  if (c <= z - 0.5 * tau) return c + 0.5 * tau;
  return 1.0 - std::sqrt(std::max(0.0, 2.0 * tau * (z - c)));
}

// ---- Tapered disk: radial profile f(r) = 1 for r ≤ r₀ = 1 − τ, (1 − r)/τ on (r₀, 1].
// Mass within radius r, divided by π: g(r) = r² for r ≤ r₀. Outside, with s = 1 − r the distance
// to the rim, the mass between r and the rim is (1/τ)·φ(s) with φ(s) = s² − (2/3)s³
// (∫ 2ρ(1−ρ)/τ dρ from 1−s to 1), so g(1) = r₀² + φ(τ)/τ = r₀² + τ − (2/3)τ².

double ramp_mass(double s) {
  return s * s - (2.0 / 3.0) * s * s * s;
}

double tapered_disk_total(double tau) {
  const double r0 = 1.0 - tau;
  return r0 * r0 + tau - (2.0 / 3.0) * tau * tau;
}

double tapered_disk_mass(double r, double tau) {
  const double r0 = 1.0 - tau;
  r = std::clamp(r, 0.0, 1.0);
  if (r <= r0) return r * r;
  return tapered_disk_total(tau) - ramp_mass(1.0 - r) / tau;
}

// Solves φ(s) = k for s ∈ [0, 1], k ∈ [0, 1/3] (φ increases there: φ'(s) = 2s(1−s) ≥ 0).
// φ(s) = k is the cubic s³ − (3/2)s² + (3/2)k = 0; with s = w + 1/2 it is depressed,
//   w³ − (3/4)w + (3/2)k − 1/4 = 0,
// with three real roots w = cos((θ − 2πj)/3), cos θ = 1 − 6k (Viète's trigonometric solution).
// The root in [0, 1] is j = 1:  s = 1/2 + cos(2π/3 − θ/3) = 1/2 − cos(π/3 + θ/3).
// θ = 2·asin(√(3k)) (as 1 − cos θ = 2 sin²(θ/2)) keeps full precision as k → 0, where s ≈ √k.
// One Newton step removes the rounding of the trigonometric functions.
double solve_ramp(double k) {
  k = std::clamp(k, 0.0, 1.0 / 3.0);
  const double theta = 2.0 * std::asin(std::min(1.0, std::sqrt(3.0 * k)));
  double s = 0.5 - std::cos(std::numbers::pi / 3.0 + theta / 3.0);
  const double slope = 2.0 * s * (1.0 - s);
  if (slope > 1e-6) s -= (ramp_mass(s) - k) / slope;
  return std::clamp(s, 0.0, 1.0);
}

// Radius with tapered radial CDF y (y ∈ [0,1]).
double tapered_disk_inverse_radial_cdf(double y, double tau) {
  const double r0 = 1.0 - tau;
  const double total = tapered_disk_total(tau);
  const double target = std::clamp(y, 0.0, 1.0) * total;
  if (target <= r0 * r0) return std::sqrt(target);
  const double outside = std::max(0.0, total - target);  // mass between the radius and the rim
  return 1.0 - std::min(tau, solve_ramp(outside * tau));
}

}  // namespace

// ---- Shutter

double shutter_density(double t, traces::ShutterShape shape, double taper) {
  if (!(t >= 0.0 && t < 1.0)) return 0.0;
  const double tau = clamp_taper(taper, traces::max_shutter_taper);
  if (shape == traces::ShutterShape::box || tau == 0.0) return 1.0;
  const double ramp = std::min({1.0, t / tau, (1.0 - t) / tau});
  return ramp / (1.0 - tau);
}

double shutter_cdf(double t, traces::ShutterShape shape, double taper) {
  const double tau = clamp_taper(taper, traces::max_shutter_taper);
  if (shape == traces::ShutterShape::box || tau == 0.0) return std::clamp(t, 0.0, 1.0);
  return trapezoid_cdf(t, tau);
}

float warp_shutter(float xi, traces::ShutterShape shape, float taper) {
  const double tau = clamp_taper(taper, traces::max_shutter_taper);
  if (shape == traces::ShutterShape::box || tau == 0.0) return xi;
  const float t = static_cast<float>(trapezoid_inverse_cdf(xi, tau));
  return std::clamp(t, 0.0f, below_one);
}

// ---- Aperture

namespace {

using concentric::quarter_pi;

// sin x and cos x for |x| ≤ π/4 (concentric_series.hpp).
void sincos_quarter(double x, double& sin_x, double& cos_x) {
  const double z = x * x;
  double s = 0.0, c = 0.0;
  for (const double k : concentric::sin_coefficients) s = s * z + k;
  for (const double k : concentric::cos_coefficients) c = c * z + k;
  sin_x = x + x * z * s;
  cos_x = 1.0 + z * c;
}

// The concentric map's polar form: radius r and angle φ of the square's point (2ξ − 1).
struct Polar {
  double r, phi;
};

Polar concentric_polar(glm::dvec2 xi) {
  // Shirley & Chiu 1997, "A low distortion map between disk and square": the square's concentric
  // rings go to the disk's circles, the position along a ring to the angle.
  const double a = 2.0 * xi.x - 1.0;
  const double b = 2.0 * xi.y - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};  // the centre (r = 0 nowhere else): no angle
  if (std::abs(a) > std::abs(b)) return {a, quarter_pi * (b / a)};  // φ ∈ (−π/4, π/4)
  return {b, 2.0 * quarter_pi - quarter_pi * (a / b)};              // φ ∈ [π/4, 3π/4]
}

// glm::vec2(concentric_disk(xi)) without the library's sin and cos, one point.
glm::vec2 concentric_disk_float(glm::vec2 xi) {
  const glm::dvec2 xd(xi);
  const Polar p = concentric_polar(xd);
  if (p.r == 0.0) return {0.0f, 0.0f};
  double c = 0.0, s = 0.0;
  if (p.phi <= quarter_pi && p.phi >= -quarter_pi) {
    sincos_quarter(p.phi, s, c);
  } else {
    // φ − π/2 ∈ [−π/4, π/4]: exact in double for φ ∈ [π/4, 3π/4] (Sterbenz), the low part of π/2
    // within an ulp.
    const double y = (p.phi - concentric::half_pi_hi) - concentric::half_pi_lo;
    double sin_y = 0.0, cos_y = 0.0;
    sincos_quarter(y, sin_y, cos_y);
    c = -sin_y;  // cos(y + π/2)
    s = cos_y;   // sin(y + π/2)
  }
  glm::vec2 out;
  if (concentric::round_to_float_surely(p.r * c, out.x) &&
      concentric::round_to_float_surely(p.r * s, out.y))
    return out;
  return glm::vec2(concentric_disk(xd));
}

}  // namespace

glm::dvec2 concentric_disk(glm::dvec2 xi) {
  const Polar p = concentric_polar(xi);
  if (p.r == 0.0) return {0.0, 0.0};
  return {p.r * std::cos(p.phi), p.r * std::sin(p.phi)};
}

double aperture_density(glm::dvec2 uv, traces::ApertureShape shape, double taper) {
  const double r = std::hypot(uv.x, uv.y);
  if (!(r <= 1.0)) return 0.0;
  const double tau = clamp_taper(taper, traces::max_aperture_taper);
  if (shape == traces::ApertureShape::disk || tau == 0.0) return 1.0 / std::numbers::pi;
  const double profile = std::min(1.0, (1.0 - r) / tau);
  return profile / (std::numbers::pi * tapered_disk_total(tau));
}

double aperture_radial_cdf(double r, traces::ApertureShape shape, double taper) {
  const double tau = clamp_taper(taper, traces::max_aperture_taper);
  r = std::clamp(r, 0.0, 1.0);
  if (shape == traces::ApertureShape::disk || tau == 0.0) return r * r;
  return tapered_disk_mass(r, tau) / tapered_disk_total(tau);
}

glm::vec2 warp_aperture(glm::vec2 xi, traces::ApertureShape shape, float taper) {
  const double tau = clamp_taper(taper, traces::max_aperture_taper);
  if (shape == traces::ApertureShape::disk || tau == 0.0) return concentric_disk_float(xi);
  const glm::dvec2 p = concentric_disk(glm::dvec2(xi));
  const double r = std::sqrt(p.x * p.x + p.y * p.y);
  if (r == 0.0) return {0.0f, 0.0f};
  // The concentric radius has CDF r²: feed that uniform value to the tapered radial inverse CDF.
  const double warped = tapered_disk_inverse_radial_cdf(r * r, tau);
  return glm::vec2(p * (warped / r));
}

void warp_apertures(std::span<const float> xu, std::span<const float> xv,
                    traces::ApertureShape shape, float taper, std::span<float> u,
                    std::span<float> v) {
  const std::size_t n = xu.size();
  if (xv.size() != n || u.size() != n || v.size() != n)
    throw InternalError("warp_apertures: the four spans differ in length");
  const double tau = clamp_taper(taper, traces::max_aperture_taper);
  std::size_t done = 0;
  if ((shape == traces::ApertureShape::disk || tau == 0.0) && active_isa() >= Isa::avx2) {
    done = n - n % 4;
    concentric::disks_avx2_fma(xu.data(), xv.data(), done, u.data(), v.data());
  }
  for (std::size_t i = done; i < n; ++i) {
    const glm::vec2 p = warp_aperture({xu[i], xv[i]}, shape, taper);
    u[i] = p.x;
    v[i] = p.y;
  }
}

}  // namespace blursim::raster
