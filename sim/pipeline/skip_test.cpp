#include "sim/pipeline/skip_test.hpp"

#include <immintrin.h>

#include <cstring>

namespace blursim::pipeline {
namespace {

// Samples [first, n) one at a time (first: where the AVX2 steps stopped, or 0).
void skip_test_from(std::size_t first, const SampleBins* bins, std::size_t n, std::uint32_t tmask,
                    std::uint64_t uvmask, std::uint64_t* words) {
  for (std::size_t i = first; i < n; ++i) {
    if (i % 64 == 0) words[i / 64] = 0;
    words[i / 64] |= ((tmask >> bins[i].t) & (uvmask >> bins[i].uv) & 1u) << (i % 64);
  }
}

// Eight samples per step: the two bins of each in a 32-bit lane (t in the low byte, uv in the
// next, as SampleBins lays them out), shifted against the broadcast masks. A variable shift by 32
// or more gives 0, so the lens bit is (lo >> uv) | (hi >> (uv − 32)) from the mask's halves.
__attribute__((target("avx2"))) void skip_test_avx2(const SampleBins* bins, std::size_t n,
                                                    std::uint32_t tmask, std::uint64_t uvmask,
                                                    std::uint64_t* words) {
  static_assert(sizeof(SampleBins) == 2);
  const __m256i t_mask = _mm256_set1_epi32(static_cast<int>(tmask));
  const __m256i uv_lo = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(uvmask)));
  const __m256i uv_hi =
      _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(uvmask >> 32)));
  const __m256i byte = _mm256_set1_epi32(0xff);
  const __m256i thirty_two = _mm256_set1_epi32(32);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    __m128i packed;
    std::memcpy(&packed, bins + i, sizeof(packed));
    const __m256i lanes = _mm256_cvtepu16_epi32(packed);
    const __m256i t = _mm256_and_si256(lanes, byte);
    const __m256i uv = _mm256_srli_epi32(lanes, 8);
    const __m256i t_bit = _mm256_srlv_epi32(t_mask, t);
    const __m256i uv_bit = _mm256_or_si256(
        _mm256_srlv_epi32(uv_lo, uv), _mm256_srlv_epi32(uv_hi, _mm256_sub_epi32(uv, thirty_two)));
    const __m256i pass = _mm256_slli_epi32(_mm256_and_si256(t_bit, uv_bit), 31);
    const auto bits = static_cast<std::uint64_t>(
        static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(pass))));
    if (i % 64 == 0) words[i / 64] = 0;
    words[i / 64] |= bits << (i % 64);
  }
  skip_test_from(i, bins, n, tmask, uvmask, words);
}

}  // namespace

void skip_test_scalar(const SampleBins* bins, std::size_t n, std::uint32_t tmask,
                      std::uint64_t uvmask, std::uint64_t* words) {
  skip_test_from(0, bins, n, tmask, uvmask, words);
}

void skip_test(const SampleBins* bins, std::size_t n, std::uint32_t tmask, std::uint64_t uvmask,
               std::uint64_t* words) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2)
    skip_test_avx2(bins, n, tmask, uvmask, words);
  else
    skip_test_scalar(bins, n, tmask, uvmask, words);
}

}  // namespace blursim::pipeline
