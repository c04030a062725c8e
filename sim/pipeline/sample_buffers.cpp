#include "sim/pipeline/sample_buffers.hpp"

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>

#include "models/common/isa.hpp"
#include "models/raster/bounds.hpp"
#include "sim/kernel/threads.hpp"

namespace blursim::pipeline {

void bins_of_scalar(const float* t, const float* u, const float* v, std::size_t n,
                    SampleBins* out) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {
        static_cast<std::uint8_t>(raster::TriangleBounds::time_bin(t[i])),
        static_cast<std::uint8_t>(raster::TriangleBounds::lens_bin(u[i]) +
                                  raster::kLensBins * raster::TriangleBounds::lens_bin(v[i]))};
}

namespace {

// time_bin and lens_bin's expressions lane for lane: the product truncated to an integer and
// clamped (a sample's values lie in [-1, 1], far inside the conversion's range).
__attribute__((target("avx2"))) inline __m256i bin(__m256 product, __m256i last) {
  return _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(product), _mm256_setzero_si256()),
                          last);
}

__attribute__((target("avx2"))) void bins_of_avx2(const float* t, const float* u, const float* v,
                                                  std::size_t n, SampleBins* out) {
  static_assert(sizeof(SampleBins) == 2 && raster::kTimeBins == 16 && raster::kLensBins == 8);
  const __m256 time_scale = _mm256_set1_ps(static_cast<float>(raster::kTimeBins));
  const __m256 lens_scale = _mm256_set1_ps(0.5f * raster::kLensBins), one = _mm256_set1_ps(1.0f);
  const __m256i last_time = _mm256_set1_epi32(raster::kTimeBins - 1);
  const __m256i last_lens = _mm256_set1_epi32(raster::kLensBins - 1);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256i kt = bin(_mm256_mul_ps(_mm256_loadu_ps(t + i), time_scale), last_time);
    const __m256i ku =
        bin(_mm256_mul_ps(_mm256_add_ps(_mm256_loadu_ps(u + i), one), lens_scale), last_lens);
    const __m256i kv =
        bin(_mm256_mul_ps(_mm256_add_ps(_mm256_loadu_ps(v + i), one), lens_scale), last_lens);
    // Each lane's two bytes, t then uv, packed to 16 bits and the lanes put back in order.
    const __m256i both =
        _mm256_or_si256(kt, _mm256_slli_epi32(_mm256_or_si256(ku, _mm256_slli_epi32(kv, 3)), 8));
    const __m256i packed = _mm256_permute4x64_epi64(_mm256_packus_epi32(both, both), 0x08);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm256_castsi256_si128(packed));
  }
  _mm256_zeroupper();
  bins_of_scalar(t + i, u + i, v + i, n - i, out + i);
}

}  // namespace

void bins_of(const float* t, const float* u, const float* v, std::size_t n, SampleBins* out) {
  if (active_isa() >= Isa::avx2)
    bins_of_avx2(t, u, v, n, out);
  else
    bins_of_scalar(t, u, v, n, out);
}

FrameStats::FrameStats(stats::Registry& r)
    : frames(r.counter("frame.count", "frames", "frames rendered")),
      pixels(r.counter("frame.pixels", "px", "W·H, summed over frames")),
      spp(r.counter("frame.spp", "samples", "visibility samples per pixel")),
      samples(r.counter("frame.samples", "samples", "W·H·spp, summed over frames")),
      effects_motion(r.counter("frame.effects.motion", "frames",
                               "frames in which motion blur is simulated (time is sampled)")),
      effects_defocus(
          r.counter("frame.effects.defocus", "frames",
                    "frames in which defocus blur is simulated (the lens is sampled)")) {}

SampleBuffers::SampleBuffers(const PatternKey& k, std::uint32_t held_rows)
    : key(k), width(k.width), height(k.height), spp(k.spp), band_rows(held_rows) {
  if (spp > kMaxSpp) throw std::logic_error("SampleBuffers: more than 64 samples per pixel");
  const std::size_t n = std::size_t{width} * band_rows * spp;
  for (auto* values : {&sx, &sy, &u, &v, &t}) {
    values->resize(n + kGatherPad);
    std::fill(values->begin() + static_cast<std::ptrdiff_t>(n), values->end(), 0.0f);
  }
  bins.resize(n);
  depth.resize(n);
  colour.resize(n);
}

SampleBuffers& SampleBuffers::for_frame(std::optional<SampleBuffers>& slot, const PatternKey& key,
                                        std::uint32_t band_rows, FrameStats& stats) {
  if (!slot || slot->key != key || slot->band_rows != band_rows) {
    slot.reset();  // the old frame's memory first
    slot.emplace(key, band_rows);
  }
  SampleBuffers& b = *slot;
  b.heat.assign(std::size_t{b.width} * b.height, 0.0f);
  b.counts.assign(std::size_t{b.width} * b.height, 0.0f);
  stats.frames.add(1);
  if (stats.frames.value() == 1) stats.spp.add(b.spp);
  stats.pixels.add(std::uint64_t{b.width} * b.height);
  stats.samples.add(std::uint64_t{b.width} * b.height * b.spp);
  stats.effects_motion.add(key.motion ? 1 : 0);
  stats.effects_defocus.add(key.defocus ? 1 : 0);
  return b;
}

void SampleBuffers::hold_rows(std::uint32_t first_row, const glm::vec4& background) {
  const std::uint32_t n_rows = std::min(band_rows, height - first_row);
  const bool draw = row0 != first_row || rows != n_rows;  // new buffers hold no rows
  row0 = first_row;
  rows = n_rows;
  const std::optional<raster::SamplePattern> pattern =
      draw ? std::optional<raster::SamplePattern>(key.pattern) : std::nullopt;
  const raster::SampleDims dims{key.motion, key.defocus};
  const std::size_t row = std::size_t{width} * spp;
  // A pixel's samples are a function of the pixel alone, so rows are drawn on every thread
  // (kernel::set_threads), each writing only its own rows: the same buffers for any thread count.
  // The pages are first touched in parallel too.
  kernel::parallel_for(rows, [&](std::size_t y) {
    const auto py = static_cast<std::uint32_t>(row0 + y);
    if (draw) {
      std::array<raster::Sample5D, kMaxSpp> pixel;
      for (std::uint32_t x = 0; x < width; ++x) {
        const std::size_t first = first_sample(x, py);
        pattern->pixel_samples(x, py, dims, std::span<raster::Sample5D>(pixel.data(), spp));
        for (std::size_t s = 0; s < spp; ++s) {
          const raster::Sample5D& smp = pixel[s];
          const std::size_t i = first + s;
          sx[i] = smp.sx, sy[i] = smp.sy, u[i] = smp.u, v[i] = smp.v, t[i] = smp.t;
        }
      }
      const std::size_t first = y * row;
      bins_of(&t[first], &u[first], &v[first], row, &bins[first]);
    }
    std::fill_n(depth.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                std::numeric_limits<float>::infinity());
    std::fill_n(colour.begin() + static_cast<std::ptrdiff_t>(y * row), row, background);
  });
}

}  // namespace blursim::pipeline
