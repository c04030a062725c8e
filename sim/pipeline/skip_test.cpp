#include "sim/pipeline/skip_test.hpp"

#include <immintrin.h>

#include <cstring>
#include <type_traits>

#include "models/common/isa.hpp"

namespace blursim::pipeline {
namespace {

bool passes(SampleBins b, SkipMasks m) {
  return ((m.time >> b.t) & (m.lens >> b.uv) & 1u) != 0;
}

bool passes(SampleBins b, const raster::LensByTime& column, const raster::LensByTime& row) {
  return ((column[b.t] >> (b.uv % raster::kLensBins)) & (row[b.t] >> (b.uv / raster::kLensBins)) &
          1u) != 0;
}

// Samples [first, n) one at a time (first: where the AVX2 steps stopped, or 0).
std::uint32_t skip_test_from(std::size_t first, const SampleBins* bins, std::size_t n,
                             std::uint32_t spp, SkipMasks tile, const PixelMasks* pixels,
                             std::uint64_t* words) {
  std::uint32_t count = 0;
  for (std::size_t i = first; i < n; ++i) {
    if (i % 64 == 0) words[i / 64] = 0;
    const bool modelled = passes(bins[i], tile);
    count += modelled ? 1u : 0u;
    const bool kept =
        modelled && (!pixels || passes(bins[i], pixels->columns[i / spp], *pixels->row));
    words[i / 64] |= std::uint64_t{kept} << (i % 64);
  }
  return count;
}

// The pass bits of eight samples (each lane: t in the low byte, uv in the next, as SampleBins
// lays them out) against per-lane masks: time, and the lens mask's low and high halves. A variable
// shift by 32 or more gives 0, so the lens bit is (lo >> uv) | (hi >> (uv − 32)).
__attribute__((target("avx2"))) inline __m256i pass_lanes(__m256i t, __m256i uv, __m256i time,
                                                          __m256i lens_lo, __m256i lens_hi) {
  const __m256i t_bit = _mm256_srlv_epi32(time, t);
  const __m256i uv_bit =
      _mm256_or_si256(_mm256_srlv_epi32(lens_lo, uv),
                      _mm256_srlv_epi32(lens_hi, _mm256_sub_epi32(uv, _mm256_set1_epi32(32))));
  return _mm256_slli_epi32(_mm256_and_si256(t_bit, uv_bit), 31);
}

struct LaneMasks {
  __m256i time, lens_lo, lens_hi;
};

__attribute__((target("avx2"))) inline LaneMasks broadcast(SkipMasks m) {
  return {_mm256_set1_epi32(static_cast<int>(m.time)),
          _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(m.lens))),
          _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(m.lens >> 32)))};
}

// A LensByTime in both 128-bit halves, for a byte shuffle by time bin.
__attribute__((target("avx2"))) inline __m256i table(const raster::LensByTime& m) {
  __m128i bytes;
  std::memcpy(&bytes, m.data(), sizeof(bytes));
  return _mm256_broadcastsi128_si256(bytes);
}

// Each lane's byte [t] of a table (t < 16 in the lane's low byte, the rest zero).
__attribute__((target("avx2"))) inline __m256i look_up(__m256i table, __m256i t) {
  return _mm256_and_si256(_mm256_shuffle_epi8(table, t), _mm256_set1_epi32(0xff));
}

// Where a step's pixel-column bytes come from: no pixel masks, one pixel's table for all eight
// lanes, or each lane's own pixel (steps that straddle pixels).
struct NoPixels {};
struct OnePixel {
  __m256i column;
  __attribute__((target("avx2"))) __m256i operator()(std::size_t, __m256i t) const {
    return look_up(column, t);
  }
};
struct LanePixels {
  const SampleBins* bins;
  const raster::LensByTime* columns;
  std::size_t spp;
  std::size_t* pixel;  // the pixel of the step's first sample
  std::size_t* index;  // that sample's index in its pixel
  __attribute__((target("avx2"))) __m256i operator()(std::size_t i, __m256i) const {
    alignas(32) std::uint32_t bytes[8];
    for (std::size_t k = 0; k < 8; ++k) {
      bytes[k] = columns[*pixel][bins[i + k].t];
      if (++*index == spp) *index = 0, ++*pixel;
    }
    return _mm256_load_si256(reinterpret_cast<const __m256i*>(bytes));
  }
};

// Eight samples from i: their bins, tested against the tile's masks (counted) and, unless
// Column is NoPixels, against their pixels' too; the pass bits go to words.
struct Step {
  const SampleBins* bins;
  LaneMasks tile;
  __m256i row;  // the row's table (table())
  std::uint64_t* words;
  std::uint32_t count = 0;

  template <typename Column>
  __attribute__((target("avx2,popcnt"))) void operator()(std::size_t i, const Column& column) {
    __m128i packed;
    std::memcpy(&packed, bins + i, sizeof(packed));
    const __m256i lanes = _mm256_cvtepu16_epi32(packed);
    const __m256i t = _mm256_and_si256(lanes, _mm256_set1_epi32(0xff));
    const __m256i uv = _mm256_srli_epi32(lanes, 8);
    __m256i pass = pass_lanes(t, uv, tile.time, tile.lens_lo, tile.lens_hi);
    count += static_cast<std::uint32_t>(
        __builtin_popcount(static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(pass)))));
    if constexpr (!std::is_same_v<Column, NoPixels>) {
      const __m256i u = _mm256_and_si256(uv, _mm256_set1_epi32(raster::kLensBins - 1));
      const __m256i v = _mm256_srli_epi32(uv, 3);
      const __m256i kept = _mm256_and_si256(_mm256_srlv_epi32(column(i, t), u),
                                            _mm256_srlv_epi32(look_up(row, t), v));
      pass = _mm256_and_si256(pass, _mm256_slli_epi32(kept, 31));
    }
    const auto bits = static_cast<std::uint64_t>(
        static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(pass))));
    if (i % 64 == 0) words[i / 64] = 0;
    words[i / 64] |= bits << (i % 64);
  }
};

__attribute__((target("avx2,popcnt"))) std::uint32_t skip_test_avx2(
    const SampleBins* bins, std::size_t n, std::uint32_t spp, SkipMasks tile,
    const PixelMasks* pixels, std::uint64_t* words) {
  static_assert(sizeof(SampleBins) == 2);
  static_assert(raster::kTimeBins == 16, "a time bin's byte found by one byte shuffle");
  Step step{bins, broadcast(tile), pixels ? table(*pixels->row) : _mm256_setzero_si256(), words};
  std::size_t i = 0;
  if (!pixels) {
    for (; i + 8 <= n; i += 8) step(i, NoPixels{});
  } else if (spp % 8 == 0) {
    // A pixel's samples fill whole steps: one broadcast of its table per pixel.
    for (std::size_t p = 0; i < n; ++p) {
      const OnePixel own{table(pixels->columns[p])};
      for (const std::size_t end = i + spp; i < end; i += 8) step(i, own);
    }
  } else {
    // Steps straddle pixels: each lane's pixel found by walking the pixels without a division.
    std::size_t p = 0, s = 0;
    const LanePixels own{bins, pixels->columns, spp, &p, &s};
    for (; i + 8 <= n; i += 8) step(i, own);
  }
  // Back to SSE code with the upper halves clean (GCC leaves this one out here): without it
  // the caller's scalar float code ran several times slower after every call.
  _mm256_zeroupper();
  return step.count + skip_test_from(i, bins, n, spp, tile, pixels, words);
}

}  // namespace

std::uint32_t skip_test_scalar(const SampleBins* bins, std::size_t n, std::uint32_t spp,
                               SkipMasks tile, const PixelMasks* pixels, std::uint64_t* words) {
  return skip_test_from(0, bins, n, spp, tile, pixels, words);
}

std::uint32_t skip_test(const SampleBins* bins, std::size_t n, std::uint32_t spp, SkipMasks tile,
                        const PixelMasks* pixels, std::uint64_t* words) {
  if (!pixels && (tile.time & 0xFFFFu) == 0xFFFFu && tile.lens == ~std::uint64_t{0}) {
    // Masks that keep all 16 time bins and all 64 lens bins (a triangle without motion or
    // defocus): every sample passes.
    for (std::size_t k = 0; k < n / 64; ++k) words[k] = ~std::uint64_t{0};
    if (n % 64) words[n / 64] = (std::uint64_t{1} << (n % 64)) - 1;
    return static_cast<std::uint32_t>(n);
  }
  return active_isa() >= Isa::avx2 ? skip_test_avx2(bins, n, spp, tile, pixels, words)
                                   : skip_test_scalar(bins, n, spp, tile, pixels, words);
}

}  // namespace blursim::pipeline
