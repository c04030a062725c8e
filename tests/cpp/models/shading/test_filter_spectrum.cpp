// The shutter and aperture spectra and their envelopes (models/shading/filter_spectrum.hpp),
// against closed forms and a 2D Cartesian quadrature of the density.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/shading/filter_spectrum.hpp"
#include "tests/cpp/models/shading/spectrum_reference.hpp"

namespace blursim::shading {
namespace {

using spectrum_test::box_closed_form;
using spectrum_test::cartesian_aperture_spectrum;
using spectrum_test::jinc_closed_form;
using spectrum_test::trapezoid_closed_form;

// Frequencies from 0 to f_max: a geometric sweep (irregular positions relative to the lobes),
// the integers and half integers where sinc has its zeros and near-peaks, and a few tiny ones.
std::vector<double> frequencies(double f_max) {
  std::vector<double> fs = {0.0, 1e-9, 1e-4, 0.01};
  for (double f = 0.0137; f <= f_max; f *= 1.031) fs.push_back(f);
  for (double f = 0.5; f <= f_max; f += 0.5) fs.push_back(f);
  fs.push_back(f_max);
  return fs;
}

const double shutter_tapers[] = {1e-4, 0.1, 0.25, 1.0 / 3.0, 0.4, 0.5};
const double aperture_tapers[] = {1e-4, 0.25, 0.5, 0.75, 1.0};

TEST(FilterSpectrum, BoxShutterIsSinc) {
  for (const double f : frequencies(400.0)) {
    EXPECT_NEAR(shading::shutter_spectrum(f, traces::ShutterShape::box, 0.0), box_closed_form(f),
                1e-9)
        << f;
  }
}

TEST(FilterSpectrum, TaperedShutterIsAProductOfSincs) {
  for (const double tau : shutter_tapers) {
    for (const double f : frequencies(300.0)) {
      EXPECT_NEAR(shading::shutter_spectrum(f, traces::ShutterShape::tapered_box, tau),
                  trapezoid_closed_form(f, tau), 1e-9)
          << "taper " << tau << " f " << f;
    }
  }
}

TEST(FilterSpectrum, DiskApertureIsJinc) {
  for (const double f : frequencies(60.0)) {
    EXPECT_NEAR(shading::aperture_spectrum(f, traces::ApertureShape::disk, 0.0),
                jinc_closed_form(f), 1e-9)
        << f;
  }
}

// No simple closed form: compare with a quadrature over (u, v) that knows nothing of Hankel
// transforms or Bessel functions.
TEST(FilterSpectrum, TaperedDiskMatchesCartesianQuadrature) {
  for (const double tau : {0.25, 0.6, 1.0}) {
    for (const double f : {0.3, 1.0, 2.7, 6.1, 11.3}) {
      EXPECT_NEAR(shading::aperture_spectrum(f, traces::ApertureShape::tapered_disk, tau),
                  cartesian_aperture_spectrum(f, traces::ApertureShape::tapered_disk, tau), 1e-9)
          << "taper " << tau << " f " << f;
    }
  }
  // The reference itself, on the disk, against the jinc.
  for (const double f : {0.3, 2.7, 11.3}) {
    EXPECT_NEAR(cartesian_aperture_spectrum(f, traces::ApertureShape::disk, 0.0),
                jinc_closed_form(f), 1e-9);
  }
}

TEST(FilterSpectrum, SpectraAreOneAtZero) {
  EXPECT_NEAR(shading::shutter_spectrum(0.0, traces::ShutterShape::box, 0.0), 1.0, 1e-14);
  EXPECT_NEAR(shading::aperture_spectrum(0.0, traces::ApertureShape::disk, 0.0), 1.0, 1e-14);
  for (const double tau : shutter_tapers) {
    EXPECT_NEAR(shading::shutter_spectrum(0.0, traces::ShutterShape::tapered_box, tau), 1.0, 1e-14)
        << tau;
  }
  for (const double tau : aperture_tapers) {
    EXPECT_NEAR(shading::aperture_spectrum(0.0, traces::ApertureShape::tapered_disk, tau), 1.0,
                1e-14)
        << tau;
  }
}

TEST(FilterSpectrum, SpectraAreEvenInFrequency) {
  for (const double f : {0.37, 2.5, 13.9}) {
    EXPECT_EQ(shading::shutter_spectrum(-f, traces::ShutterShape::tapered_box, 0.2),
              shading::shutter_spectrum(f, traces::ShutterShape::tapered_box, 0.2));
    EXPECT_EQ(shading::aperture_spectrum(-f, traces::ApertureShape::tapered_disk, 0.4),
              shading::aperture_spectrum(f, traces::ApertureShape::tapered_disk, 0.4));
  }
}

// The box's envelope 1/(πf) touches sinc's peaks and the disk's 2c₁(2πf)^(−3/2) nearly touches
// the jinc's: the tail limits they give are close to the true crossings.
TEST(FilterSpectrum, EnvelopesBoundTheSpectra) {
  for (double f = 1e-3; f < 200.0; f += 0.00731) {
    EXPECT_GE(shading::shutter_envelope(f, traces::ShutterShape::box, 0.0), box_closed_form(f))
        << f;
    for (const double tau : shutter_tapers) {
      ASSERT_GE(shading::shutter_envelope(f, traces::ShutterShape::tapered_box, tau) + 1e-15,
                trapezoid_closed_form(f, tau))
          << "taper " << tau << " f " << f;
    }
  }
  EXPECT_NEAR(shading::shutter_envelope(10.0, traces::ShutterShape::box, 0.0),
              1.0 / (10.0 * spectrum_test::pi), 1e-15);
  for (double f = 1e-3; f < 40.0; f += 0.00731) {
    ASSERT_GE(shading::aperture_envelope(f, traces::ApertureShape::disk, 0.0), jinc_closed_form(f))
        << f;
  }
  for (const double tau : aperture_tapers) {
    for (double f = 0.01; f < 25.0; f += 0.0731) {
      ASSERT_GE(shading::aperture_envelope(f, traces::ApertureShape::tapered_disk, tau) + 1e-15,
                shading::aperture_spectrum(f, traces::ApertureShape::tapered_disk, tau))
          << "taper " << tau << " f " << f;
    }
  }
  // Smoothing buys a faster decay: f^(−2) and f^(−5/2) beyond the hard shapes' f^(−1), f^(−3/2).
  EXPECT_LT(shading::shutter_envelope(100.0, traces::ShutterShape::tapered_box, 0.25),
            0.1 * shading::shutter_envelope(100.0, traces::ShutterShape::box, 0.0));
  EXPECT_LT(shading::aperture_envelope(100.0, traces::ApertureShape::tapered_disk, 0.25),
            0.1 * shading::aperture_envelope(100.0, traces::ApertureShape::disk, 0.0));
}

// sup √x·|J_ν(x)| ≤ c_ν behind the aperture envelope: a scan of (0, 60] (fine enough near the
// suprema, where √x·J_ν is flat), and beyond 60 Watson §13.74: x·(J_ν² + Y_ν²) decreases for
// ν > ½, so √x·|J_ν| ≤ √(60·(J_ν² + Y_ν²)(60)) there.
TEST(FilterSpectrum, BesselSqrtBoundsHold) {
  const double bounds[] = {bessel_j1_sqrt_bound, bessel_j2_sqrt_bound};
  for (int k = 0; k < 2; ++k) {
    const double nu = k + 1.0;
    double sup = 0.0;
    for (double x = 1e-4; x <= 60.0; x += 2e-4) {
      sup = std::max(sup, std::sqrt(x) * std::abs(std::cyl_bessel_j(nu, x)));
    }
    EXPECT_LE(sup, bounds[k]) << nu;
    EXPECT_GT(sup, bounds[k] - 1e-4) << nu << ": the bound is tight";
    const double j = std::cyl_bessel_j(nu, 60.0);
    const double y = std::cyl_neumann(nu, 60.0);
    EXPECT_LE(std::sqrt(60.0 * (j * j + y * y)), bounds[k]) << nu;
  }
}

}  // namespace
}  // namespace blursim::shading
