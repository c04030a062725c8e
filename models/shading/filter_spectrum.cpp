#include "models/shading/filter_spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "models/common/errors.hpp"

namespace blursim::shading {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;

// ---- Argument checks

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

double checked_shutter_taper(traces::ShutterShape shape, double taper) {
  if (!(taper >= 0.0 && taper <= traces::max_shutter_taper)) {
    throw InternalError("shutter taper " + number(taper) + " is outside [0, " +
                        number(traces::max_shutter_taper) +
                        "]: it is the ramp length as a fraction of the shutter (0 = box, "
                        "0.5 = triangle)");
  }
  return shape == traces::ShutterShape::box ? 0.0 : taper;
}

double checked_aperture_taper(traces::ApertureShape shape, double taper) {
  if (!(taper >= 0.0 && taper <= traces::max_aperture_taper)) {
    throw InternalError("aperture taper " + number(taper) + " is outside [0, " +
                        number(traces::max_aperture_taper) +
                        "]: it is the ramp width as a fraction of the lens radius (0 = "
                        "disk, 1 = cone)");
  }
  return shape == traces::ApertureShape::disk ? 0.0 : taper;
}

void check_eps(double eps) {
  if (!(eps > 0.0 && eps < 1.0)) {
    throw InternalError("spectrum threshold eps " + number(eps) +
                        " is outside (0, 1): it is a magnitude relative to the "
                        "spectrum's value 1 at f = 0");
  }
}

double checked_frequency(double f) {
  if (!(std::abs(f) <= max_spectrum_frequency)) {
    throw InternalError("spectrum frequency " + number(f) + " is not finite or beyond " +
                        number(max_spectrum_frequency) + " cycles");
  }
  return std::abs(f);  // real densities: |F(−f)| = |F(f)|
}

// ---- Gauss–Legendre rule on [−1, 1]

constexpr int gl_order = 16;

struct GaussLegendre {
  std::array<double, gl_order> node{};
  std::array<double, gl_order> weight{};
};

// Newton's iteration on the Legendre polynomial P_n from the usual asymptotic first guesses;
// weights 2 / ((1 − x²) P_n′(x)²) (Abramowitz & Stegun 25.4.29).
GaussLegendre make_gauss_legendre() {
  GaussLegendre gl;
  constexpr int n = gl_order;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p_prev = 1.0;
      double p = x;
      for (int k = 2; k <= n; ++k) {
        const double p_next = ((2.0 * k - 1.0) * x * p - (k - 1.0) * p_prev) / k;
        p_prev = p;
        p = p_next;
      }
      derivative = n * (x * p - p_prev) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    gl.node[static_cast<std::size_t>(i)] = x;
    gl.weight[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
  return gl;
}

const GaussLegendre& gauss_legendre() {
  static const GaussLegendre gl = make_gauss_legendre();
  return gl;
}

// Panels of at most two kernel cycles at f_max: the 16-point rule's error on e^(iαx) over [−1, 1]
// is 2^33(16!)⁴/(33·(32!)³)·α³² ≈ 7e-20 at α = 2π (A&S 25.4.30), and J₀(kr) is entire of the same
// exponential type, so 8 nodes per cycle leave only rounding.
constexpr double cycles_per_panel = 2.0;

int panel_count(double length, double f_max) {
  return std::max(1, static_cast<int>(std::ceil(length * f_max / cycles_per_panel)));
}

// ---- Densities as linear pieces between their kinks

std::vector<double> shutter_knots(double tau) {
  if (tau == 0.0) return {0.0, 1.0};
  if (tau == 0.5) return {0.0, 0.5, 1.0};
  return {0.0, tau, 1.0 - tau, 1.0};
}

std::vector<double> aperture_knots(double tau) {
  if (tau == 0.0 || tau == 1.0) return {0.0, 1.0};
  return {0.0, 1.0 - tau, 1.0};
}

// A density on [0, 1] that is linear on each piece between knots, with its one-sided values at
// the ends of each piece (it may jump at a knot).
struct LinearPieces {
  std::vector<double> knots;
  std::vector<double> left;   // value just right of knots[i]
  std::vector<double> right;  // value just left of knots[i + 1]

  std::size_t size() const { return left.size(); }
  double length(std::size_t i) const { return knots[i + 1] - knots[i]; }
  double slope(std::size_t i) const { return (right[i] - left[i]) / length(i); }
};

// Reads the pieces off the density at interior points (the knots themselves may sit on either
// side of a jump) and checks linearity at the midpoint, as the envelopes rely on it.
template <class Density>
LinearPieces measure_pieces(std::vector<double> knots, const Density& density) {
  LinearPieces pieces;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double a = knots[i];
    const double len = knots[i + 1] - a;
    const double g1 = density(a + 0.25 * len);
    const double g2 = density(a + 0.5 * len);
    const double g3 = density(a + 0.75 * len);
    if (std::abs(g2 - 0.5 * (g1 + g3)) > 1e-12 * (std::abs(g1) + std::abs(g3) + 1.0)) {
      throw InternalError("filter_spectrum: the density is not linear on [" + number(a) + ", " +
                          number(knots[i + 1]) +
                          "]; the spectrum envelopes assume linear pieces between its kinks");
    }
    const double slope = (g3 - g1) / (0.5 * len);
    pieces.left.push_back(g1 - 0.25 * len * slope);
    pieces.right.push_back(g3 + 0.25 * len * slope);
  }
  pieces.knots = std::move(knots);
  return pieces;
}

LinearPieces shutter_pieces(double tau) {
  return measure_pieces(shutter_knots(tau), [tau](double t) {
    return raster::shutter_density(t, traces::ShutterShape::tapered_box, tau);
  });
}

// The radial profile A(r) of the aperture density.
double aperture_profile(double r, double tau) {
  return raster::aperture_density(glm::dvec2(r, 0.0), traces::ApertureShape::tapered_disk, tau);
}

LinearPieces aperture_pieces(double tau) {
  return measure_pieces(aperture_knots(tau), [tau](double r) { return aperture_profile(r, tau); });
}

// ---- Envelopes (integration by parts over the pieces)

// Shutter: F(ω) = Σ_k J_k e^(−iωt_k)/(iω) + Σ_k D_k e^(−iωt_k)/(iω)², J the jumps of S and D those
// of S′ at the knots (S = 0 outside [0, 1]), as S″ = 0 on the pieces. Also |F| ≤ TV(S)/ω.
struct ShutterEnvelope {
  double jumps = 0.0;      // Σ|J|
  double kinks = 0.0;      // Σ|D|
  double variation = 0.0;  // TV(S)

  double operator()(double f) const {
    if (!(f > 0.0)) return 1.0;
    const double omega = two_pi * f;
    return std::min({1.0, variation / omega, jumps / omega + kinks / (omega * omega)});
  }

  // The f beyond which the envelope is below eps (each bound solved for eps; the min is below eps
  // past the smaller solution).
  double tail(double eps) const {
    const double by_variation = variation / (two_pi * eps);
    // jumps/ω + kinks/ω² = eps, as a quadratic in 1/ω, rationalised to stay exact as kinks → 0.
    const double by_parts =
        (jumps + std::sqrt(jumps * jumps + 4.0 * kinks * eps)) / (2.0 * eps) / two_pi;
    return std::min(by_variation, by_parts);
  }
};

ShutterEnvelope shutter_envelope_of(const LinearPieces& p) {
  ShutterEnvelope e;
  const std::size_t n = p.size();
  // S and S′ are 0 outside [0, 1], so the ends count as knots too.
  e.jumps = std::abs(p.left[0]) + std::abs(p.right[n - 1]);
  e.kinks = std::abs(p.slope(0)) + std::abs(p.slope(n - 1));
  for (std::size_t i = 1; i < n; ++i) {
    e.jumps += std::abs(p.left[i] - p.right[i - 1]);
    e.kinks += std::abs(p.slope(i) - p.slope(i - 1));
  }
  e.variation = e.jumps;
  for (std::size_t i = 0; i < n; ++i) e.variation += std::abs(p.right[i] - p.left[i]);
  return e;
}

// Aperture, k = 2πf: with r·J₀(kr) = (r·J₁(kr))′/k and r²·J₁(kr) = (r²·J₂(kr))′/k,
//   F = 2π[ (A(1⁻)J₁(k) − Σ ΔA_b·b·J₁(kb) − ∫A′·r·J₁(kr) dr) / k ]                    (once)
//     = 2π[ A(1⁻)J₁(k)/k − (A′(1⁻)J₂(k) − Σ ΔA′_b·b·J₂(kb) + ∫A′·J₂(kr) dr) / k² ]  (twice)
// over interior knots b, ΔA_b = A(b⁺) − A(b⁻) (twice: for A continuous inside the disk, on linear
// pieces, where (A′/r)′ = −A′/r²). With |J_ν(x)| ≤ c_ν/√x both become bounds in powers of k; the
// disk has A′ = 0 and the one term 2c₁k^(−3/2) left is the jinc's own envelope.
struct ApertureEnvelope {
  double once = 0.0;  // |F| ≤ 2π·c₁·once·k^(−3/2)
  double rim = 0.0;   // |A(1⁻)|
  double twice = 0.0;  // |F| ≤ 2π(c₁·rim·k^(−3/2) + c₂·twice·k^(−5/2)); ∞ if A jumps inside

  double once_bound(double k) const {
    return two_pi * bessel_j1_sqrt_bound * once / (k * std::sqrt(k));
  }
  double twice_bound(double k) const {
    return two_pi * (bessel_j1_sqrt_bound * rim / (k * std::sqrt(k)) +
                     bessel_j2_sqrt_bound * twice / (k * k * std::sqrt(k)));
  }
  double operator()(double f) const {
    if (!(f > 0.0)) return 1.0;
    const double k = two_pi * f;
    return std::min({1.0, once_bound(k), twice_bound(k)});
  }

  double tail(double eps) const {
    const double k_once = std::pow(two_pi * bessel_j1_sqrt_bound * once / eps, 2.0 / 3.0);
    double k_twice = k_once;
    if (std::isfinite(twice)) {
      // twice_bound decreases in k; it is below 2·max(term) so the root lies between these.
      const double t1 = two_pi * bessel_j1_sqrt_bound * rim / eps;
      const double t2 = two_pi * bessel_j2_sqrt_bound * twice / eps;
      double lo = std::max(std::pow(t1, 2.0 / 3.0), std::pow(t2, 0.4));
      double hi = std::max(std::pow(2.0 * t1, 2.0 / 3.0), std::pow(2.0 * t2, 0.4));
      for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (twice_bound(mid) > eps ? lo : hi) = mid;
      }
      k_twice = hi;
    }
    return std::min(k_once, k_twice) / two_pi;
  }
};

ApertureEnvelope aperture_envelope_of(const LinearPieces& p) {
  ApertureEnvelope e;
  const std::size_t n = p.size();
  e.rim = std::abs(p.right[n - 1]);
  e.once = e.rim;
  e.twice = std::abs(p.slope(n - 1));
  for (std::size_t i = 0; i < n; ++i) {
    const double a = p.knots[i];
    const double b = p.knots[i + 1];
    const double s = std::abs(p.slope(i));
    e.once += s * (2.0 / 3.0) * (b * std::sqrt(b) - a * std::sqrt(a));  // ∫|A′|√r dr
    e.twice += s * 2.0 * (std::sqrt(b) - std::sqrt(a));                 // ∫|A′|/√r dr
    if (i > 0) {
      const double jump = std::abs(p.left[i] - p.right[i - 1]);
      e.once += jump * std::sqrt(a);
      if (jump > 1e-12 * (std::abs(p.left[i]) + 1.0))
        e.twice = std::numeric_limits<double>::infinity();
      e.twice += std::abs(p.slope(i) - p.slope(i - 1)) * std::sqrt(a);
    }
  }
  return e;
}

// ---- The transforms by quadrature

// A transform's value F(f) and slope F′(f).
struct Sample {
  double f = 0.0;
  std::complex<double> value;
  std::complex<double> slope;
};

// Ŝ about the shutter's centre, e^(iπf)·Ŝ(f) (same magnitude; real for a symmetric S):
// Σ over pieces and panels of e^(−iωc)·Σ_i w_i S(½ + c + h x_i) e^(−iωh x_i), c the panel centre
// minus ½. The node phases e^(−iωh x_i) are shared by all panels of a piece, so an evaluation
// costs 16 sincos per piece, one per panel and a few multiply-adds per node.
class ShutterTransform {
 public:
  ShutterTransform(double tau, double f_max) {
    const GaussLegendre& gl = gauss_legendre();
    const std::vector<double> knots = shutter_knots(tau);
    for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
      Piece piece;
      const int panels = panel_count(knots[k + 1] - knots[k], f_max);
      piece.half = 0.5 * (knots[k + 1] - knots[k]) / panels;
      for (int j = 0; j < panels; ++j) {
        const double centre = knots[k] + (2 * j + 1) * piece.half;
        piece.centre.push_back(centre - 0.5);
        for (std::size_t i = 0; i < gl_order; ++i) {
          const double t = centre + piece.half * gl.node[i];
          const double w = piece.half * gl.weight[i] *
                           raster::shutter_density(t, traces::ShutterShape::tapered_box, tau);
          piece.weighted.push_back(w);
          const double d2 = (t - 0.5) * (t - 0.5);
          fourth_moment_ += w * d2 * d2;
        }
      }
      pieces_.push_back(std::move(piece));
    }
  }

  // F′ = Σ w·S·(−2πi(t − ½))·e^(−iω(t − ½)), with t − ½ = c + h x_i split the same way.
  Sample operator()(double f) const {
    const GaussLegendre& gl = gauss_legendre();
    const double omega = two_pi * f;
    std::complex<double> value = 0.0;
    std::complex<double> moment = 0.0;  // Σ w·S·(t − ½)·e^(−iω(t − ½))
    for (const Piece& piece : pieces_) {
      std::array<std::complex<double>, gl_order> node_phase{};
      for (std::size_t i = 0; i < gl_order; ++i) {
        node_phase[i] = std::polar(1.0, -omega * piece.half * gl.node[i]);
      }
      const double* w = piece.weighted.data();
      for (const double centre : piece.centre) {
        std::complex<double> sum = 0.0;
        std::complex<double> offset_sum = 0.0;  // Σ w·S·x_i·phase
        for (std::size_t i = 0; i < gl_order; ++i) {
          sum += w[i] * node_phase[i];
          offset_sum += (w[i] * gl.node[i]) * node_phase[i];
        }
        w += gl_order;
        const std::complex<double> panel_phase = std::polar(1.0, -omega * centre);
        value += panel_phase * sum;
        moment += panel_phase * (centre * sum + piece.half * offset_sum);
      }
    }
    return {f, value, std::complex<double>(0.0, -two_pi) * moment};
  }

  // |F⁗| ≤ (2π)⁴·∫(t − ½)⁴ S dt (by the same rule, exact for this polynomial).
  double fourth_derivative_bound() const {
    return two_pi * two_pi * two_pi * two_pi * fourth_moment_;
  }

 private:
  struct Piece {
    double half = 0.0;             // panel half-width
    std::vector<double> centre;    // panel centres minus ½
    std::vector<double> weighted;  // w_i·h·S at the nodes, gl_order per panel
  };
  std::vector<Piece> pieces_;
  double fourth_moment_ = 0.0;
};

// Â(f) = 2π∫₀¹ A(r) J₀(2πfr) r dr (real), Â′(f) = −2π∫₀¹ A(r) J₁(2πfr) 2πr² dr: one
// std::cyl_bessel_j per node for the value, another for the slope.
class ApertureTransform {
 public:
  ApertureTransform(double tau, double f_max) {
    const GaussLegendre& gl = gauss_legendre();
    const std::vector<double> knots = aperture_knots(tau);
    for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
      const int panels = panel_count(knots[k + 1] - knots[k], f_max);
      const double half = 0.5 * (knots[k + 1] - knots[k]) / panels;
      for (int j = 0; j < panels; ++j) {
        const double centre = knots[k] + (2 * j + 1) * half;
        for (std::size_t i = 0; i < gl_order; ++i) {
          const double r = centre + half * gl.node[i];
          const double w = two_pi * half * gl.weight[i] * aperture_profile(r, tau) * r;
          radius_.push_back(r);
          weighted_.push_back(w);
          fourth_moment_ += w * r * r * r * r;
        }
      }
    }
  }

  double value(double f) const {
    const double k = two_pi * f;
    double sum = 0.0;
    for (std::size_t i = 0; i < radius_.size(); ++i) {
      sum += weighted_[i] * std::cyl_bessel_j(0.0, k * radius_[i]);
    }
    return sum;
  }

  Sample operator()(double f) const {
    const double k = two_pi * f;
    double slope = 0.0;
    for (std::size_t i = 0; i < radius_.size(); ++i) {
      slope -= weighted_[i] * radius_[i] * std::cyl_bessel_j(1.0, k * radius_[i]);
    }
    return {f, value(f), two_pi * slope};
  }

  // Along one axis the 2D transform is ∫∫A e^(−2πifu): |F⁗| ≤ (2π)⁴E[u⁴] = (2π)⁴·(3/8)·E[r⁴]
  // (E[cos⁴] = 3/8), E[r⁴] = 2π∫A r⁵ dr by the same rule (exact for this polynomial).
  double fourth_derivative_bound() const {
    return two_pi * two_pi * two_pi * two_pi * 0.375 * fourth_moment_;
  }

 private:
  std::vector<double> radius_;
  std::vector<double> weighted_;  // 2π·w_i·h·A(r)·r at the nodes
  double fourth_moment_ = 0.0;
};

// ---- The bound search

// max over s ∈ [0, w] of |p(s)|, p the cubic with p(0) = ya, p′(0) = da, p(w) = yb, p′(w) = db:
// the ends and the real roots of p′ inside.
double hermite_max_abs(double ya, double da, double yb, double db, double w) {
  const double dy = (yb - ya) / w;
  const double c2 = (3.0 * dy - 2.0 * da - db) / w;
  const double c3 = (da + db - 2.0 * dy) / (w * w);
  const auto p = [&](double s) { return ya + s * (da + s * (c2 + s * c3)); };
  double best = std::max(std::abs(ya), std::abs(yb));
  const auto consider = [&](double s) {
    if (s > 0.0 && s < w) best = std::max(best, std::abs(p(s)));
  };
  // p′(s) = 3c3·s² + 2c2·s + da, roots by the cancellation-free form.
  const double qa = 3.0 * c3;
  const double qb = 2.0 * c2;
  const double disc = qb * qb - 4.0 * qa * da;
  if (disc >= 0.0) {
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    if (qa != 0.0) consider(q / qa);
    if (q != 0.0) consider(da / q);
  }
  return best;
}

// sup{f : |F(f)| ≥ eps} for a transform that is below eps beyond f_tail, with |F⁗| ≤ m4.
// An interval [a, b] is certified below eps when the cubic Hermite interpolant of F's values and
// slopes at its ends, plus its error bound m4·w⁴/384 (per real and imaginary part), stays below
// eps: far tighter than a Lipschitz or curvature bound, so few intervals need halving.
template <class Transform>
class CrossingSearch {
 public:
  CrossingSearch(const Transform& transform, double m4, double eps)
      : transform_(transform), m4_(m4), eps_(eps) {}

  double run(double f_tail) const {
    // Steps of a quarter cycle, below the lobe widths (≥ ½ cycle for both filters).
    constexpr double step = 0.25;
    Sample b = transform_(f_tail);
    if (std::abs(b.value) >= eps_) return f_tail;
    while (true) {
      const Sample a = transform_(std::max(0.0, b.f - step));
      if (const std::optional<double> found = last_above(a, b)) return *found;
      if (a.f == 0.0) return 0.0;  // unreachable: |F(0)| = 1 > eps
      b = a;
    }
  }

 private:
  bool certified(const Sample& a, const Sample& b) const {
    const double w = b.f - a.f;
    const double error = m4_ * (w * w) * (w * w) / 384.0;
    const double re =
        hermite_max_abs(a.value.real(), a.slope.real(), b.value.real(), b.slope.real(), w);
    const double im =
        hermite_max_abs(a.value.imag(), a.slope.imag(), b.value.imag(), b.slope.imag(), w);
    return std::hypot(re + error, im + error) < eps_;
  }

  // sup{f ∈ [a, b] : |F(f)| ≥ eps} to within 1e-10·b, given |F| < eps on [b, ∞); nullopt when
  // [a, b] is certified below eps. Splitting the upper part off first keeps the invariant; any
  // split point is correct, and where a crossing is bracketed the split goes to either side of the
  // cubic model's prediction of it, which converges much faster than halving (the model's error
  // falls like w⁴) once the interval is a fraction of a lobe.
  std::optional<double> last_above(const Sample& a, const Sample& b) const {
    if (certified(a, b)) return std::nullopt;
    const double tolerance = 1e-10 * b.f;
    if (b.f - a.f <= tolerance) return b.f;
    if (const std::optional<std::pair<double, double>> around =
            predicted_crossing(a, b, tolerance)) {
      const Sample hi = transform_(around->second);
      if (const std::optional<double> found = last_above(hi, b)) return found;
      const Sample lo = transform_(around->first);
      if (const std::optional<double> found = last_above(lo, hi)) return found;
      return last_above(a, lo);
    }
    const Sample m = transform_(0.5 * (a.f + b.f));
    if (const std::optional<double> found = last_above(m, b)) return found;
    return last_above(a, m);
  }

  // When |F(a)| ≥ eps > |F(b)|: an interval [c − η, c + η] around the crossing c of the cubic
  // Hermite model of |F| with eps, η a few times the model's error over its slope (at least half
  // the tolerance), if that is much narrower than [a, b].
  std::optional<std::pair<double, double>> predicted_crossing(const Sample& a, const Sample& b,
                                                              double tolerance) const {
    const double ya = std::abs(a.value);
    const double yb = std::abs(b.value);
    if (!(ya >= eps_ && yb < eps_)) return std::nullopt;
    const auto magnitude_slope = [](const Sample& x, double y) {
      return y > 0.0 ? std::real(std::conj(x.value) * x.slope) / y : 0.0;
    };
    const double da = magnitude_slope(a, ya);
    const double db = magnitude_slope(b, yb);
    const double w = b.f - a.f;
    const double dy = (yb - ya) / w;
    const double c2 = (3.0 * dy - 2.0 * da - db) / w;
    const double c3 = (da + db - 2.0 * dy) / (w * w);
    const auto model = [&](double s) { return ya + s * (da + s * (c2 + s * c3)); };
    double lo = 0.0;  // model ≥ eps
    double hi = w;    // model < eps
    for (int i = 0; i < 100 && hi - lo > 1e-3 * tolerance; ++i) {
      const double mid = 0.5 * (lo + hi);
      (model(mid) >= eps_ ? lo : hi) = mid;
    }
    const double c = a.f + 0.5 * (lo + hi);
    const double slope = std::abs(da + (lo + hi) * c2 + 0.75 * (lo + hi) * (lo + hi) * c3);
    const double error = m4_ * (w * w) * (w * w) / 384.0;
    const double eta = std::max(0.5 * tolerance, 4.0 * error / std::max(slope, 1e-300));
    if (!(eta < 0.125 * w) || c - eta <= a.f || c + eta >= b.f) return std::nullopt;
    return std::pair{c - eta, c + eta};
  }

  const Transform& transform_;
  double m4_;
  double eps_;
};

template <class Transform>
double find_crossing(const Transform& transform, double eps, double f_tail) {
  return CrossingSearch<Transform>(transform, transform.fourth_derivative_bound(), eps).run(f_tail);
}

// A little above the envelope's root, so that rounding in the measured constants cannot put the
// tail limit below a true crossing.
double padded_tail(double tail, double eps, const char* what) {
  const double padded = tail * (1.0 + 1e-9) + 1e-12;
  if (!(padded <= max_spectrum_frequency)) {
    throw InternalError(std::string(what) + " spectrum threshold eps " + number(eps) +
                        " is too small: the spectrum may stay above it out to " + number(padded) +
                        " cycles, beyond the supported " + number(max_spectrum_frequency));
  }
  return padded;
}

}  // namespace

double shutter_spectrum(double f, traces::ShutterShape shape, double taper) {
  const double tau = checked_shutter_taper(shape, taper);
  f = checked_frequency(f);
  return std::abs(ShutterTransform(tau, f)(f).value);
}

double aperture_spectrum(double f, traces::ApertureShape shape, double taper) {
  const double tau = checked_aperture_taper(shape, taper);
  f = checked_frequency(f);
  return std::abs(ApertureTransform(tau, f).value(f));
}

double shutter_envelope(double f, traces::ShutterShape shape, double taper) {
  const double tau = checked_shutter_taper(shape, taper);
  f = checked_frequency(f);
  return shutter_envelope_of(shutter_pieces(tau))(f);
}

double aperture_envelope(double f, traces::ApertureShape shape, double taper) {
  const double tau = checked_aperture_taper(shape, taper);
  f = checked_frequency(f);
  return aperture_envelope_of(aperture_pieces(tau))(f);
}

double shutter_bound(traces::ShutterShape shape, double taper, double eps) {
  const double tau = checked_shutter_taper(shape, taper);
  check_eps(eps);
  const ShutterEnvelope envelope = shutter_envelope_of(shutter_pieces(tau));
  const double f_tail = padded_tail(envelope.tail(eps), eps, "shutter");
  return find_crossing(ShutterTransform(tau, f_tail), eps, f_tail);
}

double aperture_bound(traces::ApertureShape shape, double taper, double eps) {
  const double tau = checked_aperture_taper(shape, taper);
  check_eps(eps);
  const ApertureEnvelope envelope = aperture_envelope_of(aperture_pieces(tau));
  const double f_tail = padded_tail(envelope.tail(eps), eps, "aperture");
  return find_crossing(ApertureTransform(tau, f_tail), eps, f_tail);
}

FilterBounds filter_bounds(traces::ShutterShape s, double shutter_taper, traces::ApertureShape a,
                           double aperture_taper, double eps) {
  return {shutter_bound(s, shutter_taper, eps), aperture_bound(a, aperture_taper, eps)};
}

}  // namespace blursim::shading
