#include "models/raster/sample_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "models/common/errors.hpp"
#include "models/common/isa.hpp"
#include "models/raster/sample_hash.hpp"

namespace blursim::raster {

namespace {

// What a hash is for: each group of dimensions has its own streams, so drawing one group never
// consumes or shifts the numbers of another (the consistency property).
enum Purpose : std::uint64_t {
  purpose_sobol_seed = 1,      // (dimension)
  purpose_random_value = 2,    // (dimension, sample)
  purpose_jitter_offset = 3,   // (dimension, sample)
  purpose_column_shuffle = 4,  // (group, column): the row substrata of one grid column
  purpose_row_shuffle = 5,     // (group, row): the column substrata of one grid row
  purpose_pairing = 6,         // (group): which cell/stratum each sample takes
};

// Dimension numbers shared by the patterns: 0,1 position; 2,3 lens; 4 shutter.
constexpr unsigned dim_sx = 0;
constexpr unsigned dim_sy = 1;
constexpr unsigned dim_lu = 2;
constexpr unsigned dim_lv = 3;
constexpr unsigned dim_t = 4;

std::uint32_t hash32(std::uint64_t h) {
  return static_cast<std::uint32_t>(h >> 32);
}

// Fisher–Yates shuffle of 0..n−1 driven by a counter-based hash of (key, purpose, a, step).
void shuffled_identity(std::span<std::uint8_t> perm, std::uint64_t key, std::uint64_t purpose,
                       std::uint64_t a) {
  const std::uint64_t stream = sample_hash(key, purpose, a);
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<std::uint8_t>(i);
  for (std::size_t i = perm.size(); i > 1; --i) {
    // Lemire's multiply-shift: a uniform index below i from 32 random bits (bias < i/2^32).
    const std::uint64_t r = hash32(sample_hash(stream, i));
    const std::size_t j = static_cast<std::size_t>((r * i) >> 32);
    std::swap(perm[i - 1], perm[j]);
  }
}

// A jitter in [δ, 1−δ) with δ = 2^-16: the value (q + j)/N then stays at least 2^-22 away from
// its stratum's edges, more than a float's rounding, so the float lands in its own stratum.
double jitter(std::uint64_t key, unsigned dim, std::uint32_t sample) {
  constexpr double delta = 0x1p-16;
  const double unit =
      sample_unit_float(hash32(sample_hash(key, purpose_jitter_offset << 8 | dim, sample)));
  return delta + (1.0 - 2.0 * delta) * unit;
}

float stratum_value(std::uint32_t stratum, double j, std::uint32_t strata) {
  return static_cast<float>((static_cast<double>(stratum) + j) / static_cast<double>(strata));
}

void check(bool ok, const std::string& what) {
  if (!ok) throw InternalError("sample pattern: " + what);
}

}  // namespace

SamplePattern::SamplePattern(const PatternSettings& settings) : settings_(settings) {
  const PatternSettings& s = settings_;
  check(s.spp >= 1 && s.spp <= PatternSettings::max_spp,
        "spp = " + std::to_string(s.spp) + " is outside 1.." +
            std::to_string(PatternSettings::max_spp) + "; choose a sample count in that range");
  check(s.kind == PatternKind::sobol || s.kind == PatternKind::random ||
            s.kind == PatternKind::jittered,
        "unknown pattern kind " + std::to_string(static_cast<std::uint32_t>(s.kind)));
  check(s.shutter == traces::ShutterShape::box || s.shutter == traces::ShutterShape::tapered_box,
        "unknown shutter shape " + std::to_string(static_cast<std::uint32_t>(s.shutter)));
  check(s.aperture == traces::ApertureShape::disk ||
            s.aperture == traces::ApertureShape::tapered_disk,
        "unknown aperture shape " + std::to_string(static_cast<std::uint32_t>(s.aperture)));
  check(s.shutter_taper >= 0.0f && s.shutter_taper <= traces::max_shutter_taper,
        "shutter taper " + std::to_string(s.shutter_taper) +
            " is outside [0, 0.5] (the ramp length at each end, as a fraction of the shutter)");
  check(s.aperture_taper >= 0.0f && s.aperture_taper <= traces::max_aperture_taper,
        "aperture taper " + std::to_string(s.aperture_taper) +
            " is outside [0, 1] (the fraction of the lens radius over which the weight falls)");
  check(s.t_ref >= 0.0f && s.t_ref < 1.0f,
        "t_ref " + std::to_string(s.t_ref) + " is outside [0, 1)");

  for (std::uint32_t m = 1; m * m <= s.spp; ++m) {
    if (s.spp % m == 0) grid_columns_ = m;
  }
  grid_rows_ = s.spp / grid_columns_;

  for (unsigned d = 0; d < sobol_dimensions; ++d) {
    for (std::uint32_t i = 0; i < s.spp; ++i) sobol_points_[d][i] = sobol_uint(i, d);
  }
}

void SamplePattern::pixel_samples(std::uint32_t px, std::uint32_t py, SampleDims dims,
                                  std::span<Sample5D> out) const {
  check(out.size() == settings_.spp,
        "pixel_samples needs room for exactly spp = " + std::to_string(settings_.spp) +
            " samples, got " + std::to_string(out.size()));
  const std::uint64_t key = sample_pixel_key(px, py, settings_.seed);
  switch (settings_.kind) {
    case PatternKind::sobol:
      sobol_samples(key, dims, out);
      break;
    case PatternKind::random:
      random_samples(key, dims, out);
      break;
    case PatternKind::jittered:
      jittered_samples(key, dims, out);
      break;
  }
  if (!dims.lens) {
    for (Sample5D& s : out) s.u = s.v = 0.0f;
  }
  if (!dims.time) {
    for (Sample5D& s : out) s.t = settings_.t_ref;
  }
}

namespace {

// Samples i = 0 .. spp−1 from value(dimension, i) in [0, 1): pixel position, then the warped
// lens and time only where drawn (undrawn ones keep their reference values). The lens points are
// warped together (warp_apertures: several at once).
template <class Value>
void fill_samples(const PatternSettings& s, SampleDims dims, std::span<Sample5D> out,
                  const Value& value) {
  float lens_u[PatternSettings::max_spp], lens_v[PatternSettings::max_spp];
  if (dims.lens) {
    float xi_u[PatternSettings::max_spp], xi_v[PatternSettings::max_spp];
    for (std::uint32_t i = 0; i < s.spp; ++i) {
      xi_u[i] = value(dim_lu, i);
      xi_v[i] = value(dim_lv, i);
    }
    warp_apertures({xi_u, s.spp}, {xi_v, s.spp}, s.aperture, s.aperture_taper, {lens_u, s.spp},
                   {lens_v, s.spp});
  }
  for (std::uint32_t i = 0; i < s.spp; ++i) {
    Sample5D& o = out[i];
    o.sx = value(dim_sx, i);
    o.sy = value(dim_sy, i);
    if (dims.lens) {
      o.u = lens_u[i];
      o.v = lens_v[i];
    }
    if (dims.time) o.t = warp_shutter(value(dim_t, i), s.shutter, s.shutter_taper);
  }
}

// Dimension d's scrambled values of samples 0 .. n−1, in one pass per dimension so that the
// integer hash runs on several samples at once (AVX2 where the CPU has it and active_isa allows
// it: the same integers, so the same floats).
inline void scrambled_values_of(const std::uint32_t* points, std::uint32_t seed, std::uint32_t n,
                                float* out) {
  for (std::uint32_t i = 0; i < n; ++i) out[i] = sample_unit_float(owen_scramble(points[i], seed));
}
__attribute__((target("avx2"))) void scrambled_values_avx2(const std::uint32_t* points,
                                                           std::uint32_t seed, std::uint32_t n,
                                                           float* out) {
  scrambled_values_of(points, seed, n, out);
}
void scrambled_values_sse2(const std::uint32_t* points, std::uint32_t seed, std::uint32_t n,
                           float* out) {
  scrambled_values_of(points, seed, n, out);
}
void scrambled_values(const std::uint32_t* points, std::uint32_t seed, std::uint32_t n,
                      float* out) {
  if (active_isa() >= Isa::avx2)
    scrambled_values_avx2(points, seed, n, out);
  else
    scrambled_values_sse2(points, seed, n, out);
}

}  // namespace

void SamplePattern::sobol_samples(std::uint64_t key, SampleDims dims,
                                  std::span<Sample5D> out) const {
  float values[sobol_dimensions][PatternSettings::max_spp];
  const std::uint32_t n = settings_.spp;
  for (unsigned d = 0; d < sobol_dimensions; ++d) {
    if ((d == dim_lu || d == dim_lv) && !dims.lens) continue;
    if (d == dim_t && !dims.time) continue;
    scrambled_values(sobol_points_[d], hash32(sample_hash(key, purpose_sobol_seed, d)), n,
                     values[d]);
  }
  fill_samples(settings_, dims, out, [&](unsigned d, std::uint32_t i) { return values[d][i]; });
}

void SamplePattern::random_samples(std::uint64_t key, SampleDims dims,
                                   std::span<Sample5D> out) const {
  const auto value = [&](unsigned d, std::uint32_t i) {
    return sample_unit_float(hash32(sample_hash(key, purpose_random_value << 8 | d, i)));
  };
  fill_samples(settings_, dims, out, value);
}

void SamplePattern::jittered_samples(std::uint64_t key, SampleDims dims,
                                     std::span<Sample5D> out) const {
  const PatternSettings& s = settings_;
  const std::uint32_t n_samples = s.spp;
  const std::uint32_t m = grid_columns_;
  const std::uint32_t n = grid_rows_;

  // Multi-jittered square for group g (dims d0, d1): cell c = (c mod m, c div m) of the m×n grid;
  // within its column the cell takes row substratum column_perm[x][y] (a permutation of n per
  // column), within its row the column substratum row_perm[y][x] (a permutation of m per row), so
  // the N columns and N rows of width 1/N hold one sample each too (Chiu, Shirley, Wang 1994).
  // Sample i takes cell cell_of[i], a per-pixel permutation, which decouples the groups.
  const auto square = [&](unsigned group, unsigned d0, unsigned d1, auto&& emit) {
    std::uint8_t column_perm[PatternSettings::max_spp][PatternSettings::max_spp];
    std::uint8_t row_perm[PatternSettings::max_spp][PatternSettings::max_spp];
    std::uint8_t cell_of[PatternSettings::max_spp];
    for (std::uint32_t x = 0; x < m; ++x) {
      shuffled_identity({column_perm[x], n}, key, purpose_column_shuffle << 8 | group, x);
    }
    for (std::uint32_t y = 0; y < n; ++y) {
      shuffled_identity({row_perm[y], m}, key, purpose_row_shuffle << 8 | group, y);
    }
    shuffled_identity({cell_of, n_samples}, key, purpose_pairing, group);
    for (std::uint32_t i = 0; i < n_samples; ++i) {
      const std::uint32_t c = cell_of[i];
      const std::uint32_t x = c % m;
      const std::uint32_t y = c / m;
      const std::uint32_t qx = x * n + column_perm[x][y];
      const std::uint32_t qy = y * m + row_perm[y][x];
      emit(i, stratum_value(qx, jitter(key, d0, i), n_samples),
           stratum_value(qy, jitter(key, d1, i), n_samples));
    }
  };

  square(0, dim_sx, dim_sy, [&](std::uint32_t i, float a, float b) {
    out[i].sx = a;
    out[i].sy = b;
  });
  if (dims.lens) {
    square(1, dim_lu, dim_lv, [&](std::uint32_t i, float a, float b) {
      const glm::vec2 uv = warp_aperture({a, b}, s.aperture, s.aperture_taper);
      out[i].u = uv.x;
      out[i].v = uv.y;
    });
  }
  if (dims.time) {
    std::uint8_t stratum[PatternSettings::max_spp];
    shuffled_identity({stratum, n_samples}, key, purpose_pairing, 2);
    for (std::uint32_t i = 0; i < n_samples; ++i) {
      const float xi = stratum_value(stratum[i], jitter(key, dim_t, i), n_samples);
      out[i].t = warp_shutter(xi, s.shutter, s.shutter_taper);
    }
  }
}

}  // namespace blursim::raster
