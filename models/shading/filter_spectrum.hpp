// Filter spectrum bounds (MODEL.md §5): how far out in frequency the shutter S(t) and the aperture
// A(u,v) of models/raster/shape_warp.hpp reach. The pixel is O = L₀ ∗ A ∗ S ∗ R, so Ô = L̂₀·Â·Ŝ·R̂
// and shading may be low-passed wherever Â·Ŝ is negligible; f_S and f_A are where "negligible"
// (below ε) starts for good.
//
// The spectra are computed by quadrature from the normalised densities (shutter_density,
// aperture_density), never from closed forms: composite 16-point Gauss–Legendre on each linear
// piece of the density (split at the shutter's kinks τ and 1−τ and the disk's 1−τ), in panels of
// at most two kernel cycles. The aperture is radially symmetric, so its 2D transform is the Hankel
// transform Â(f) = 2π∫₀¹ A(r)·J₀(2πfr)·r dr. Against the closed forms (box → sinc, trapezoid →
// product of two sincs, disk → jinc) and a 2D Cartesian quadrature the tests find errors ~1e-15.
//
// The bound f_ε = sup{f : |F(f)| ≥ ε} is found in three steps:
//  1. A tail limit from an envelope |F(f)| ≤ E(f), obtained by integrating by parts once or twice
//     over the linear pieces (the envelope constants are measured from the density, which must be
//     linear between its kinks; an InternalError says so otherwise):
//       shutter  E = min(1, TV(S)/ω, ΣJ/ω + ΣD/ω²), ω = 2πf, with J the jumps of S and D the
//                jumps of S′ (box: 1/(πf), which sinc's peaks touch; trapezoid: ∝ 1/f²);
//       aperture with |J_ν(x)| ≤ c_ν/√x, the one-step bound ∝ k^(−3/2) and, for a profile
//                continuous inside the disk, the two-step bound c₁|A(1⁻)|k^(−3/2) + ∝ k^(−5/2)
//                (k = 2πf; disk: exactly 2c₁k^(−3/2), the jinc's own envelope).
//     Beyond the f where E = ε, |F| < ε: nothing there needs to be looked at.
//  2. From that limit downwards, quarter-cycle intervals [a, b] are certified below ε or split:
//     F and F′ at both ends give the cubic Hermite interpolant, whose error is at most
//     M₄(b − a)⁴/384 with M₄ = (2π)⁴·E[(x − x̄)⁴] ≥ |F⁗| (the density's fourth moment about its
//     centre), so no lobe between samples can be missed.
//  3. The first interval that cannot be certified holds the crossing; it is split (upper part
//     first, so everything above stays certified) by halving or, once the cubic model predicts
//     the crossing well, on either side of the prediction, until it is 1e-10·f wide. Its upper
//     end is the bound, which is thus never below the true crossing (up to quadrature rounding,
//     ~1e-15) nor above it by more than 1e-10 relative.
//
// Bounds (ε the threshold; f_S in cycles per shutter, f_A in cycles per unit CoC radius; printed
// by the spectrum test FilterBound.PrintsTheHeaderTableAndCost):
//
//                        ε = 0.2     0.1    0.05    0.02    0.01
//   f_S box                1.562   2.681   5.652  15.567  31.543
//   f_S tapered_box 0.1    1.685   2.897   4.125   6.347   7.500
//   f_S tapered_box 0.25   1.075   2.192   2.411   3.418   6.303
//   f_S tapered_box 0.5    1.284   1.476   1.616   3.445   5.362   (triangle)
//   f_A disk               0.490   0.939   1.453   2.906   4.436
//   f_A tapered_disk 0.25  0.555   1.038   1.534   2.200   2.750
//   f_A tapered_disk 0.5   0.619   0.695   1.223   1.343   1.758
//   f_A tapered_disk 1     0.672   0.768   0.833   1.627   1.780   (cone)
//
// The bounds jump where ε passes the height of a side lobe (the box's first three side lobes are
// 0.217, 0.128, 0.091 high), and they are not monotone in the taper: a ramp lowers the side lobes
// but, with the outer edges fixed, also narrows the filter and so widens its main lobe. At coarse
// ε that can win: the shutter with taper 0.1 reaches further than the box for ε ≥ 0.1, and the
// disk with taper 0.25 further than the hard disk for ε ≥ 0.05 (its first side lobe, 0.120 high,
// sits further out). At ε ≤ 0.02 all the tapers in the table narrow the range, by up to 6× for the
// shutter and 2.5× for the aperture.
//
// Cost (release, processor time on the shared 2-core build machine): at most ~0.7 ms per call
// for ε ≥ 0.01; at ε = 0.001, 0.05–4 ms for the shutter and 3–20 ms for the aperture (the worst
// is a disk with a taper of about 0.01: a disk's envelope, a slightly faster decay). The cost
// grows like 1/ε for the box shutter (f_S ∝ 1/ε and an evaluation costs O(f)), like ε^(−1/2) for
// a tapered one, and like ε^(−4/3) for the disk (f_A ∝ ε^(−2/3), and both the node count and the
// cost of a std::cyl_bessel_j call grow linearly with f; an evaluation makes two per node). The
// search itself takes 10–40 evaluations. filter_bounds() is meant to be called once per
// configuration, not per primitive.
#pragma once

#include "models/raster/shape_warp.hpp"

namespace blursim::shading {

// The largest frequency (cycles) the spectra and bounds are evaluated at: quadrature cost and
// memory grow linearly with it; a box shutter reaches it at ε ≈ 3e-6.
inline constexpr double max_spectrum_frequency = 1e5;

// sup over x > 0 of √x·|J_ν(x)| for ν = 1, 2, rounded up (the suprema are 0.825031 at x ≈ 2.166 and
// 0.868421 at x ≈ 3.311; beyond them the peaks fall towards √(2/π) ≈ 0.797885). Tested.
inline constexpr double bessel_j1_sqrt_bound = 0.8251;
inline constexpr double bessel_j2_sqrt_bound = 0.8685;

// |Ŝ(f)|: magnitude of the Fourier transform of the normalised shutter density S(t) on [0,1)
// at frequency f in cycles per shutter (|Ŝ(0)| = 1; even in f).
double shutter_spectrum(double f, traces::ShutterShape shape, double taper);

// |Â(f)|: magnitude of the 2D Fourier transform of the normalised aperture density on the unit
// disk at radial frequency f in cycles per unit lens radius (radially symmetric; |Â(0)| = 1; even
// in f).
double aperture_spectrum(double f, traces::ApertureShape shape, double taper);

// The envelopes E(f) ≥ |Ŝ(f)|, |Â(f)| for f > 0 of step 1 above (non-increasing in f; 1 at f = 0).
double shutter_envelope(double f, traces::ShutterShape shape, double taper);
double aperture_envelope(double f, traces::ApertureShape shape, double taper);

// The smallest f ≥ 0 beyond which the magnitude stays below eps for all larger frequencies
// (f_S in cycles per shutter, f_A in cycles per unit CoC radius). eps in (0, 1).
double shutter_bound(traces::ShutterShape shape, double taper, double eps);
double aperture_bound(traces::ApertureShape shape, double taper, double eps);

// Both bounds for one configuration, computed once (cheap to copy).
struct FilterBounds {
  double f_shutter;
  double f_aperture;
};
FilterBounds filter_bounds(traces::ShutterShape s, double shutter_taper, traces::ApertureShape a,
                           double aperture_taper, double eps);

// All functions throw InternalError for a taper outside [0, traces::max_shutter_taper] or
// [0, traces::max_aperture_taper], eps outside (0, 1), a non-finite f or |f| >
// max_spectrum_frequency, and an eps so small that the bound would lie beyond
// max_spectrum_frequency.

}  // namespace blursim::shading
