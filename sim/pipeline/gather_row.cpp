#include "sim/pipeline/gather_row.hpp"

#include <immintrin.h>

#include <array>
#include <bit>

#include "models/common/isa.hpp"
#include "models/geometry/lens.hpp"

namespace blursim::pipeline {

std::size_t gather_row_scalar(const RowSamples& row, const std::uint64_t* words,
                              std::uint32_t row_bits, const BatchColumns& out, std::size_t m) {
  const float fy = static_cast<float>(row.y);
  for (std::size_t k = 0; k < (row.slots + 63) / 64; ++k)
    for (std::uint64_t bits = words[k]; bits; bits &= bits - 1) {
      const std::size_t slot = k * 64 + static_cast<std::size_t>(std::countr_zero(bits));
      const auto column = static_cast<std::uint32_t>(slot / row.spp);
      out.place[m] = row_bits | static_cast<std::uint32_t>(slot);
      out.x[m] =
          geometry::px_to_ndc_x(static_cast<float>(row.x0 + column) + row.sx[slot], row.width);
      out.y[m] = geometry::px_to_ndc_y(fy + row.sy[slot], row.height);
      out.u[m] = row.u[slot];
      out.v[m] = row.v[slot];
      out.t[m] = row.t[slot];
      ++m;
    }
  return m;
}

namespace {

// For each byte of pass bits, the lanes of its set bits in order (the rest 0): a permutation
// that packs a step's kept values to the front.
using PackTable = std::array<std::array<std::int32_t, 8>, 256>;
constexpr PackTable make_pack_table() {
  PackTable table{};
  for (std::size_t b = 0; b < 256; ++b) {
    std::size_t n = 0;
    for (std::int32_t lane = 0; lane < 8; ++lane)
      if ((b >> lane) & 1u) table[b][n++] = lane;
  }
  return table;
}
alignas(32) constexpr PackTable kPackTable = make_pack_table();

// Eight values from `values`, the kept ones moved to the front.
__attribute__((target("avx2"))) inline __m256 packed(const float* values, __m256i lanes) {
  return _mm256_permutevar8x32_ps(_mm256_loadu_ps(values), lanes);
}

__attribute__((target("avx2,popcnt"))) std::size_t gather_row_avx2(const RowSamples& row,
                                                                   const std::uint64_t* words,
                                                                   std::uint32_t row_bits,
                                                                   const BatchColumns& out,
                                                                   std::size_t m) {
  // A slot's pixel column, slot / spp, as floor((slot + ½)·fl(1/spp)): the quotient lies at
  // least ½/spp from an integer, and the product's two roundings move it by at most
  // (slot + ½)/spp·2^−23, less than that for slots below 2^22 (a row has at most 2^14).
  const __m256 inv_spp = _mm256_set1_ps(1.0f / static_cast<float>(row.spp));
  const __m256 half = _mm256_set1_ps(0.5f), one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f);
  const __m256 x0 = _mm256_set1_ps(static_cast<float>(row.x0));
  const __m256 fy = _mm256_set1_ps(static_cast<float>(row.y));
  const __m256 width = _mm256_set1_ps(row.width), height = _mm256_set1_ps(row.height);
  const __m256i place_bits = _mm256_set1_epi32(static_cast<int>(row_bits));
  const std::size_t steps = (row.slots + 7) / 8;
  for (std::size_t k = 0; k < steps; ++k) {
    const std::uint64_t word = words[k / 8];
    if (word == 0) {  // a whole word of slots without a kept sample
      k |= 7;
      continue;
    }
    const auto byte = static_cast<std::uint32_t>((word >> (8 * (k % 8))) & 0xFFu);
    if (byte == 0) continue;
    const __m256i lanes =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kPackTable[byte].data()));
    const std::size_t first = 8 * k;
    const __m256i slot = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(first)), lanes);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.place + m),
                        _mm256_or_si256(slot, place_bits));
    const __m256 column =
        _mm256_floor_ps(_mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(slot), half), inv_spp));
    // px_to_ndc_x(x, W) = x / W · 2 − 1 and px_to_ndc_y(y, H) = 1 − y / H · 2, rounded as there.
    const __m256 x = _mm256_add_ps(_mm256_add_ps(x0, column), packed(row.sx + first, lanes));
    _mm256_storeu_ps(out.x + m, _mm256_sub_ps(_mm256_mul_ps(_mm256_div_ps(x, width), two), one));
    const __m256 y = _mm256_add_ps(fy, packed(row.sy + first, lanes));
    _mm256_storeu_ps(out.y + m, _mm256_sub_ps(one, _mm256_mul_ps(_mm256_div_ps(y, height), two)));
    _mm256_storeu_ps(out.u + m, packed(row.u + first, lanes));
    _mm256_storeu_ps(out.v + m, packed(row.v + first, lanes));
    _mm256_storeu_ps(out.t + m, packed(row.t + first, lanes));
    m += static_cast<std::size_t>(__builtin_popcount(byte));
  }
  // Back to SSE code with the upper halves clean (see skip_test.cpp).
  _mm256_zeroupper();
  return m;
}

}  // namespace

std::size_t gather_row(const RowSamples& row, const std::uint64_t* words, std::uint32_t row_bits,
                       const BatchColumns& out, std::size_t m) {
  return active_isa() >= Isa::avx2 ? gather_row_avx2(row, words, row_bits, out, m)
                                   : gather_row_scalar(row, words, row_bits, out, m);
}

}  // namespace blursim::pipeline
