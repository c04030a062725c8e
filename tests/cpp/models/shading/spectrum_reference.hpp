// Independent references for the filter spectrum tests: the closed forms, a Gauss–Legendre rule
// of another order than the library's, and a brute-force 2D Cartesian quadrature of the aperture.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "models/raster/shape_warp.hpp"

namespace blursim::shading::spectrum_test {

constexpr double pi = std::numbers::pi;

inline double sinc(double x) {
  return x == 0.0 ? 1.0 : std::sin(x) / x;
}

// |Ŝ| of the box: |sin(πf)/(πf)|.
inline double box_closed_form(double f) {
  return std::abs(sinc(pi * f));
}

// |Ŝ| of the trapezoid with ramps τ: the box of width 1 − τ convolved with the box of width τ.
inline double trapezoid_closed_form(double f, double tau) {
  return std::abs(sinc(pi * f * (1.0 - tau)) * sinc(pi * f * tau));
}

// |Â| of the uniform disk: |2J₁(2πf)/(2πf)|.
inline double jinc_closed_form(double f) {
  const double x = 2.0 * pi * f;
  return x == 0.0 ? 1.0 : std::abs(2.0 * std::cyl_bessel_j(1.0, x) / x);
}

// An n-point Gauss–Legendre rule on [−1, 1] (Newton on P_n).
struct Rule {
  std::vector<double> node;
  std::vector<double> weight;
};

inline Rule gauss_legendre(int n) {
  Rule rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.node.push_back(x);
    rule.weight.push_back(2.0 / ((1.0 - x * x) * dp * dp));
  }
  return rule;
}

// ∫_a^b g with x = m − h·cos θ, θ ∈ [0, π], in `panels` Gauss–Legendre panels: the substitution
// crowds nodes at both ends, where chords of circles (√ terms) and kinks crossed at an angle
// (^(3/2) terms) would otherwise slow the convergence down to algebraic.
template <class G>
std::complex<double> clustered_integral(double a, double b, int panels, const Rule& rule,
                                        const G& g) {
  const double m = 0.5 * (a + b);
  const double h = 0.5 * (b - a);
  const double dtheta = pi / panels;
  std::complex<double> sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double c = (p + 0.5) * dtheta;
    for (std::size_t i = 0; i < rule.node.size(); ++i) {
      const double theta = c + 0.5 * dtheta * rule.node[i];
      const double x = m - h * std::cos(theta);
      sum += 0.5 * dtheta * rule.weight[i] * h * std::sin(theta) * g(x);
    }
  }
  return sum;
}

// |∫∫ A(u,v) e^(−2πifu) du dv| over the disk, straight from aperture_density on a Cartesian
// (u, v) quadrature split where the density or its chords have kinks (|u|, |v| at the ramp's
// inner radius, the rim, and 0 for the cone's tip).
inline double cartesian_aperture_spectrum(double f, traces::ApertureShape shape, double tau) {
  static const Rule rule = gauss_legendre(20);
  const double r0 = 1.0 - tau;
  std::vector<double> us = {-1.0, 0.0, 1.0};
  if (r0 > 0.0 && r0 < 1.0) us = {-1.0, -r0, 0.0, r0, 1.0};
  std::complex<double> total = 0.0;
  for (std::size_t k = 0; k + 1 < us.size(); ++k) {
    const int outer_panels = 8 + static_cast<int>(std::ceil(3.0 * f * (us[k + 1] - us[k])));
    total += clustered_integral(us[k], us[k + 1], outer_panels, rule, [&](double u) {
      const double half_chord = std::sqrt(std::max(0.0, 1.0 - u * u));
      std::vector<double> vs = {-half_chord, 0.0, half_chord};
      if (std::abs(u) < r0 && tau > 0.0) {
        const double inner = std::sqrt(r0 * r0 - u * u);
        vs = {-half_chord, -inner, 0.0, inner, half_chord};
      }
      std::complex<double> column = 0.0;
      for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
        column += clustered_integral(vs[j], vs[j + 1], 4, rule, [&](double v) {
          return std::complex<double>(raster::aperture_density({u, v}, shape, tau), 0.0);
        });
      }
      return column * std::polar(1.0, -2.0 * pi * f * u);
    });
  }
  return std::abs(total);
}

// sup{f : m(f) ≥ eps} by a forward scan of [0, f_max] at `step` (every lobe of the closed forms is
// wider than that) and bisection between the last grid point at or above eps and the next one.
template <class M>
double scan_crossing(const M& magnitude, double eps, double f_max, double step) {
  double last = 0.0;
  const int n = static_cast<int>(std::ceil(f_max / step));
  for (int i = 0; i <= n; ++i) {
    const double f = i * step;
    if (magnitude(f) >= eps) last = f;
  }
  double lo = last;
  double hi = last + step;
  for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (magnitude(mid) >= eps ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace blursim::shading::spectrum_test
