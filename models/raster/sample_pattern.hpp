// The visibility samples of a pixel (MODEL.md §2): N samples (sx, sy, u, v, t) per pixel, chosen
// per frame, drawing only the dimensions the frame needs (§10).
//
// Patterns:
//   sobol     (default) the 5D Sobol sequence (sample_sobol.hpp), Owen-scrambled with a seed per
//             pixel and dimension; sample i of a pixel is point i of its scrambled sequence.
//             Dimensions 0,1 → (sx, sy); 2,3 → the lens square; 4 → the shutter value.
//   random    every coordinate an independent uniform from a counter-based hash.
//   jittered  multi-jittered (sx, sy) and lens square (an m×n grid with m·n = N, one sample per
//             cell and per row/column substratum of width 1/N, permutations shuffled per pixel),
//             N strata for the shutter value, the three groups paired by random permutations.
// The lens square goes to the unit disk by the concentric map and then the aperture warp, the
// shutter value through the shutter warp (shape_warp.hpp), so every sample has equal weight.
//
// Properties (all tested):
// - Deterministic: a pure function of (settings, px, py); no state changes between calls, so the
//   order in which pixels are asked for does not matter.
// - Dimensions not drawn: t = t_ref when `time` is false, (u, v) = (0, 0) when `lens` is false.
// - Consistency across effects: the value of a drawn dimension group ((sx, sy), (u, v), t) does not
//   depend on which other groups are drawn: a motion-only run sees the same (sx, sy, t) as a 5D
//   run, a defocus-only run the same (sx, sy, u, v), a static run the same (sx, sy).
// - Ranges: sx, sy, t ∈ [0, 1); u² + v² ≤ 1 (up to float rounding).
// - sobol: for every pixel, each 2^k-sample prefix of (sx, sy) is a (0,k,2)-net; jittered: (sx, sy)
//   is stratified on the m×n grid and on N columns and N rows.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <utility>

#include "models/raster/sample_sobol.hpp"
#include "models/raster/shape_warp.hpp"

namespace blursim::raster {

struct Sample5D {
  float sx, sy;  // position inside the pixel, [0,1)
  float u, v;    // lens position on the unit disk (0,0 when defocus is not drawn)
  float t;       // time in [0,1) (t_ref when motion is not drawn)
  friend bool operator==(const Sample5D&, const Sample5D&) = default;
};

// Which dimension groups a frame (or draw) needs beyond the pixel position.
struct SampleDims {
  bool time = false;  // motion blur: draw t
  bool lens = false;  // defocus: draw (u, v)
};

enum class PatternKind : std::uint32_t { sobol, random, jittered };
inline constexpr std::array<std::pair<std::string_view, PatternKind>, 3> pattern_kind_names{
    {{"sobol", PatternKind::sobol},
     {"random", PatternKind::random},
     {"jittered", PatternKind::jittered}}};

struct PatternSettings {
  static constexpr std::uint32_t max_spp = 64;

  PatternKind kind = PatternKind::sobol;
  std::uint64_t seed = 0;  // the frame seed
  std::uint32_t spp = 16;  // 1 .. max_spp
  traces::ShutterShape shutter = traces::ShutterShape::box;
  float shutter_taper = 0.0f;  // 0 .. 0.5 (tapered_box only)
  traces::ApertureShape aperture = traces::ApertureShape::disk;
  float aperture_taper = 0.0f;  // 0 .. 1 (tapered_disk only)
  float t_ref = 0.5f;           // [0, 1): the time of every sample when motion is not drawn
  bool operator==(const PatternSettings&) const = default;
};

// Built once per frame. Throws InternalError when a setting is out of range.
class SamplePattern {
 public:
  explicit SamplePattern(const PatternSettings& settings);

  // The spp samples of pixel (px, py), drawing only the dimensions in `dims`.
  // `out.size()` must equal spp (InternalError otherwise).
  void pixel_samples(std::uint32_t px, std::uint32_t py, SampleDims dims,
                     std::span<Sample5D> out) const;

  const PatternSettings& settings() const { return settings_; }
  std::uint32_t spp() const { return settings_.spp; }

 private:
  void sobol_samples(std::uint64_t key, SampleDims dims, std::span<Sample5D> out) const;
  void random_samples(std::uint64_t key, SampleDims dims, std::span<Sample5D> out) const;
  void jittered_samples(std::uint64_t key, SampleDims dims, std::span<Sample5D> out) const;

  PatternSettings settings_;
  std::uint32_t grid_columns_ = 1;  // jittered: m (the largest divisor of spp ≤ √spp)
  std::uint32_t grid_rows_ = 1;     // jittered: n = spp / m
  // Unscrambled Sobol points 0 .. spp−1, dimension-major: sobol_points_[d][i].
  std::uint32_t sobol_points_[sobol_dimensions][PatternSettings::max_spp] = {};
};

}  // namespace blursim::raster
