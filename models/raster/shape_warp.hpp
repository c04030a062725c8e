// Shutter and aperture weight shapes (MODEL.md §1) and the warps that turn uniform numbers into
// samples distributed like them, so that every visibility sample carries equal weight.
//
// Shutter S(t) on [0,1):
//   box          S = 1.
//   tapered_box  a trapezoid: S rises linearly over [0, τ), is flat on [τ, 1−τ], falls linearly
//                over (1−τ, 1); τ ∈ [0, 0.5] is the ramp length as a fraction of the shutter
//                (0 = box, 0.5 = triangle). Normalised by ∫S = 1 − τ.
// Aperture A(u,v) on the unit disk, radially symmetric, r = |(u,v)|:
//   disk          A = 1/π.
//   tapered_disk  A ∝ 1 for r ≤ 1−τ, falling linearly to 0 at r = 1; τ ∈ [0, 1] (0 = disk,
//                 1 = cone). Normalised over the disk.
// Tapers outside those ranges are clamped into them (the sampler's settings reject them first).
//
// The warps are exact inverse CDFs (closed forms: square roots for the shutter and the inner part
// of the disk, the trigonometric root of a cubic for the disk's ramp), so the pushed-forward
// density of a uniform input is the shape's density up to float rounding.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <span>

#include "traces/format/trace.hpp"

namespace blursim::raster {

// Inverse CDF of the shutter shape: xi ∈ [0,1) → t ∈ [0,1), monotone non-decreasing in xi.
// The box is the identity.
float warp_shutter(float xi, traces::ShutterShape shape, float taper);

// Unit square → unit disk. `disk` is the concentric map; `tapered_disk` follows it with the
// radial inverse CDF of the tapered density (the concentric map's radius r has CDF r², independent
// of the angle, so remapping r alone gives the tapered density). |result| ≤ 1 up to float rounding.
glm::vec2 warp_aperture(glm::vec2 xi, traces::ApertureShape shape, float taper);

// warp_aperture of every point (xu[i], xv[i]) into (u[i], v[i]), bit-identical to it; the disk's
// map runs four points at a time at the avx2 level (AVX2 with FMA, models/common/isa.hpp). The
// four spans have one length.
void warp_apertures(std::span<const float> xu, std::span<const float> xv,
                    traces::ApertureShape shape, float taper, std::span<float> u,
                    std::span<float> v);

// The concentric (Shirley–Chiu 1997) map from [0,1)² to the unit disk: area-preserving, so a
// uniform input gives a uniform disk; squares map to annular sectors, keeping stratification.
glm::dvec2 concentric_disk(glm::dvec2 xi);

// The normalised densities: shutter_density integrates to 1 over [0,1), aperture_density to 1 over
// the unit disk (0 outside the disk).
double shutter_density(double t, traces::ShutterShape shape, double taper);
double aperture_density(glm::dvec2 uv, traces::ApertureShape shape, double taper);

// The CDFs behind the warps (for tests): the shutter CDF on [0,1], and the aperture's radial CDF
// P(|(u,v)| ≤ r) on [0,1].
double shutter_cdf(double t, traces::ShutterShape shape, double taper);
double aperture_radial_cdf(double r, traces::ApertureShape shape, double taper);

}  // namespace blursim::raster
