// The filter spectrum bounds f_S and f_A (models/shading/filter_spectrum.hpp, MODEL.md §5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

#include "models/common/errors.hpp"
#include "models/shading/filter_spectrum.hpp"
#include "tests/cpp/models/shading/spectrum_reference.hpp"

namespace blursim::shading {
namespace {

using spectrum_test::jinc_closed_form;
using spectrum_test::pi;
using spectrum_test::scan_crossing;
using spectrum_test::trapezoid_closed_form;

const double table_eps[] = {0.2, 0.1, 0.05, 0.02, 0.01};

// The bound is the upper end of an interval 1e-10·f wide around the crossing; the reference
// crossing comes from a dense scan and bisection of the closed form.
constexpr double relative_tolerance = 1e-9;

TEST(FilterBound, ShutterMatchesClosedFormScan) {
  for (const double tau : {0.0, 0.01, 0.1, 0.25, 0.37, 0.5}) {
    for (const double eps : {0.2, 0.1, 0.05, 0.02, 0.01, 0.003, 0.001}) {
      // |sinc(πf(1−τ))·sinc(πfτ)| ≤ 1/(π(1−τ)f): nothing at or above eps beyond f_max.
      const double f_max = 1.0 / (pi * (1.0 - tau) * eps) + 1.0;
      const double expected = scan_crossing(
          [tau](double f) { return trapezoid_closed_form(f, tau); }, eps, f_max, 1e-3);
      const double bound = shading::shutter_bound(traces::ShutterShape::tapered_box, tau, eps);
      EXPECT_NEAR(bound, expected, relative_tolerance * expected)
          << "taper " << tau << " eps " << eps;
      EXPECT_GE(bound, expected * (1.0 - 1e-12)) << "never below the crossing";
    }
  }
}

TEST(FilterBound, DiskApertureMatchesJincScan) {
  for (const double eps : {0.2, 0.1, 0.05, 0.02, 0.01, 0.003}) {
    // |J₁| ≤ 1/√2 (Watson §13.42), so |2J₁(x)/x| ≤ √2/x: nothing at or above eps beyond f_max.
    const double f_max = std::sqrt(2.0) / (2.0 * pi * eps) + 1.0;
    const double expected = scan_crossing(jinc_closed_form, eps, f_max, 1e-3);
    const double bound = shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps);
    EXPECT_NEAR(bound, expected, relative_tolerance * expected) << "eps " << eps;
  }
}

// No closed form: the bound must be a crossing to 1e-9 relative (|Â| = eps there by the Cartesian
// quadrature as well) with |Â| < eps after it, out to the envelope's tail.
TEST(FilterBound, TaperedDiskBoundIsTheLastCrossing) {
  for (const double tau : {0.01, 0.25, 0.5, 1.0}) {
    for (const double eps : {0.1, 0.02, 0.005}) {
      const double bound = shading::aperture_bound(traces::ApertureShape::tapered_disk, tau, eps);
      EXPECT_GE(shading::aperture_spectrum(bound * (1.0 - 1e-9),
                                           traces::ApertureShape::tapered_disk, tau),
                eps)
          << "taper " << tau << " eps " << eps;
      EXPECT_LT(shading::aperture_spectrum(bound * (1.0 + 1e-9),
                                           traces::ApertureShape::tapered_disk, tau),
                eps)
          << "taper " << tau << " eps " << eps;
      EXPECT_NEAR(spectrum_test::cartesian_aperture_spectrum(
                      bound, traces::ApertureShape::tapered_disk, tau),
                  eps, 1e-9)
          << "taper " << tau << " eps " << eps;
      double tail = bound;
      while (shading::aperture_envelope(tail, traces::ApertureShape::tapered_disk, tau) >= eps)
        tail += 0.5;
      for (double f = bound + 1e-3; f <= tail; f += 0.01) {
        ASSERT_LT(shading::aperture_spectrum(f, traces::ApertureShape::tapered_disk, tau), eps)
            << "taper " << tau << " eps " << eps << " f " << f;
      }
    }
  }
}

TEST(FilterBound, MonotoneInEps) {
  const double eps_sweep[] = {0.5, 0.3, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02, 0.01, 0.005};
  for (const double tau : {0.0, 0.1, 0.25, 0.5}) {
    double previous = 0.0;
    for (const double eps : eps_sweep) {
      const double bound = shading::shutter_bound(traces::ShutterShape::tapered_box, tau, eps);
      EXPECT_GE(bound, previous) << "shutter taper " << tau << " eps " << eps;
      previous = bound;
    }
  }
  for (const double tau : {0.0, 0.25, 0.5, 1.0}) {
    double previous = 0.0;
    for (const double eps : eps_sweep) {
      const double bound = shading::aperture_bound(traces::ApertureShape::tapered_disk, tau, eps);
      EXPECT_GE(bound, previous) << "aperture taper " << tau << " eps " << eps;
      previous = bound;
    }
  }
}

// "Smoothing the aperture filter a little can narrow the frequency range a lot": the ramps
// remove the side lobes that keep the hard shapes above eps far out.
TEST(FilterBound, SmoothingNarrowsTheShutterBound) {
  for (const double eps : {0.1, 0.05, 0.02, 0.01}) {
    const double hard = shading::shutter_bound(traces::ShutterShape::box, 0.0, eps);
    const double soft = shading::shutter_bound(traces::ShutterShape::tapered_box, 0.25, eps);
    EXPECT_LT(soft, hard) << eps;
    if (eps <= 0.05) {
      EXPECT_LT(soft, 0.5 * hard) << eps << ": by a lot";
    }
    std::printf("eps %.2f: f_S box %.4f, taper 0.25 %.4f (x%.2f)\n", eps, hard, soft, soft / hard);
  }
}

TEST(FilterBound, SmoothingNarrowsTheApertureBound) {
  for (const double eps : {0.1, 0.05, 0.02, 0.01}) {
    const double hard = shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps);
    for (const double tau : {0.5, 1.0}) {
      EXPECT_LT(shading::aperture_bound(traces::ApertureShape::tapered_disk, tau, eps), hard)
          << "taper " << tau << " eps " << eps;
    }
    if (eps <= 0.02) {
      const double soft = shading::aperture_bound(traces::ApertureShape::tapered_disk, 0.25, eps);
      EXPECT_LT(soft, 0.8 * hard) << eps;
      std::printf("eps %.2f: f_A disk %.4f, taper 0.25 %.4f (x%.2f)\n", eps, hard, soft,
                  soft / hard);
    }
  }
}

// Not every taper helps at every eps: the tapered disk keeps its outer radius, so a quarter taper
// shrinks the aperture's effective size, which widens the main lobe and pushes the first side
// lobe out (peak 0.120 at f ≈ 0.92 against the disk's 0.132 at 0.81). Above that side lobe's
// height, f_A grows by 5-11%; below it (eps ≤ 0.02 or so) the faster decay wins.
TEST(FilterBound, AQuarterTaperWidensTheApertureAtCoarseEps) {
  for (const double eps : {0.1, 0.05}) {
    const double hard = shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps);
    const double soft = shading::aperture_bound(traces::ApertureShape::tapered_disk, 0.25, eps);
    EXPECT_GT(soft, hard) << eps;
    EXPECT_LT(soft, 1.15 * hard) << eps;
    std::printf("eps %.2f: f_A disk %.4f, taper 0.25 %.4f (x%.2f)\n", eps, hard, soft, soft / hard);
  }
}

TEST(FilterBound, TaperZeroIsTheHardShape) {
  for (const double f : {0.0, 0.3, 1.7, 25.25}) {
    EXPECT_EQ(shading::shutter_spectrum(f, traces::ShutterShape::tapered_box, 0.0),
              shading::shutter_spectrum(f, traces::ShutterShape::box, 0.0));
    EXPECT_EQ(shading::aperture_spectrum(f, traces::ApertureShape::tapered_disk, 0.0),
              shading::aperture_spectrum(f, traces::ApertureShape::disk, 0.0));
  }
  for (const double eps : table_eps) {
    EXPECT_EQ(shading::shutter_bound(traces::ShutterShape::tapered_box, 0.0, eps),
              shading::shutter_bound(traces::ShutterShape::box, 0.0, eps));
    EXPECT_EQ(shading::aperture_bound(traces::ApertureShape::tapered_disk, 0.0, eps),
              shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps));
  }
  // The hard shapes ignore their (in-range) taper.
  EXPECT_EQ(shading::shutter_bound(traces::ShutterShape::box, 0.3, 0.1),
            shading::shutter_bound(traces::ShutterShape::box, 0.0, 0.1));
  EXPECT_EQ(shading::aperture_bound(traces::ApertureShape::disk, 0.7, 0.1),
            shading::aperture_bound(traces::ApertureShape::disk, 0.0, 0.1));
}

TEST(FilterBound, FilterBoundsCombinesBoth) {
  const shading::FilterBounds b = shading::filter_bounds(
      traces::ShutterShape::tapered_box, 0.1, traces::ApertureShape::tapered_disk, 0.25, 0.05);
  EXPECT_EQ(b.f_shutter, shading::shutter_bound(traces::ShutterShape::tapered_box, 0.1, 0.05));
  EXPECT_EQ(b.f_aperture, shading::aperture_bound(traces::ApertureShape::tapered_disk, 0.25, 0.05));
}

template <class F>
void expect_invalid(const F& call, const std::string& mentions) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one mentioning '" << mentions << "'";
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
  }
}

TEST(FilterBound, InvalidArgumentsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double eps : {0.0, 1.0, -0.1, 1.5, nan}) {
    expect_invalid([&] { shading::shutter_bound(traces::ShutterShape::box, 0.0, eps); }, "eps");
    expect_invalid([&] { shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps); }, "eps");
    expect_invalid(
        [&] {
          shading::filter_bounds(traces::ShutterShape::box, 0.0, traces::ApertureShape::disk, 0.0,
                                 eps);
        },
        "(0, 1)");
  }
  for (const double taper : {-0.01, 0.51, nan, inf}) {
    expect_invalid([&] { shading::shutter_bound(traces::ShutterShape::tapered_box, taper, 0.1); },
                   "shutter taper");
    expect_invalid([&] { shading::shutter_spectrum(1.0, traces::ShutterShape::box, taper); },
                   "[0, 0.5]");
  }
  for (const double taper : {-0.01, 1.01, nan}) {
    expect_invalid(
        [&] { shading::aperture_bound(traces::ApertureShape::tapered_disk, taper, 0.1); },
        "aperture taper");
    expect_invalid([&] { shading::aperture_envelope(1.0, traces::ApertureShape::disk, taper); },
                   "[0, 1]");
  }
  for (const double f : {nan, inf, -inf, 2.0 * max_spectrum_frequency}) {
    expect_invalid([&] { shading::shutter_spectrum(f, traces::ShutterShape::box, 0.0); },
                   "frequency");
    expect_invalid([&] { shading::aperture_spectrum(f, traces::ApertureShape::disk, 0.0); },
                   "frequency");
  }
  // A box shutter stays above 1e-7 out to 3e6 cycles.
  expect_invalid([&] { shading::shutter_bound(traces::ShutterShape::box, 0.0, 1e-7); },
                 "too small");
}

// The table in filter_spectrum.hpp (kept current: its 3-decimal values are checked), and what a
// call costs.
TEST(FilterBound, PrintsTheHeaderTableAndCost) {
  struct Row {
    const char* name;
    bool shutter;
    double taper;
    double f[5];
  };
  const Row rows[] = {
      {"f_S box", true, 0.0, {1.562, 2.681, 5.652, 15.567, 31.543}},
      {"f_S tapered_box 0.1", true, 0.1, {1.685, 2.897, 4.125, 6.347, 7.500}},
      {"f_S tapered_box 0.25", true, 0.25, {1.075, 2.192, 2.411, 3.418, 6.303}},
      {"f_S tapered_box 0.5", true, 0.5, {1.284, 1.476, 1.616, 3.445, 5.362}},
      {"f_A disk", false, 0.0, {0.490, 0.939, 1.453, 2.906, 4.436}},
      {"f_A tapered_disk 0.25", false, 0.25, {0.555, 1.038, 1.534, 2.200, 2.750}},
      {"f_A tapered_disk 0.5", false, 0.5, {0.619, 0.695, 1.223, 1.343, 1.758}},
      {"f_A tapered_disk 1", false, 1.0, {0.672, 0.768, 0.833, 1.627, 1.780}},
  };
  std::printf("%-22s", "eps =");
  for (const double eps : table_eps) std::printf("%8.2f", eps);
  std::printf("\n");
  for (const Row& row : rows) {
    std::printf("%-22s", row.name);
    for (std::size_t i = 0; i < std::size(table_eps); ++i) {
      const double f = row.shutter ? shading::shutter_bound(traces::ShutterShape::tapered_box,
                                                            row.taper, table_eps[i])
                                   : shading::aperture_bound(traces::ApertureShape::tapered_disk,
                                                             row.taper, table_eps[i]);
      std::printf("%8.3f", f);
      EXPECT_NEAR(f, row.f[i], 5.0001e-4) << row.name << " eps " << table_eps[i];
    }
    std::printf("\n");
  }
  // Processor time rather than wall time: the build machine is shared.
  const auto time_ms = [](const auto& call) {
    const std::clock_t start = std::clock();
    double sink = 0.0;
    constexpr int repeats = 3;
    for (int i = 0; i < repeats; ++i) sink += call();
    EXPECT_GT(sink, 0.0);
    return 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / repeats;
  };
  for (const double eps : {0.1, 0.01, 0.001}) {
    std::printf(
        "eps %-6g CPU ms per call: shutter box %.2f, taper 0.01 %.2f, 0.25 %.2f; "
        "aperture disk %.2f, taper 0.25 %.2f, 1 %.2f\n",
        eps, time_ms([&] { return shading::shutter_bound(traces::ShutterShape::box, 0.0, eps); }),
        time_ms(
            [&] { return shading::shutter_bound(traces::ShutterShape::tapered_box, 0.01, eps); }),
        time_ms(
            [&] { return shading::shutter_bound(traces::ShutterShape::tapered_box, 0.25, eps); }),
        time_ms([&] { return shading::aperture_bound(traces::ApertureShape::disk, 0.0, eps); }),
        time_ms([&] {
          return shading::aperture_bound(traces::ApertureShape::tapered_disk, 0.25, eps);
        }),
        time_ms([&] {
          return shading::aperture_bound(traces::ApertureShape::tapered_disk, 1.0, eps);
        }));
  }
}

}  // namespace
}  // namespace blursim::shading
