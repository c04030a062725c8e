// The 5D Sobol sequence and its hash-based Owen scrambling (MODEL.md §2, the default pattern).
//
// Generator matrices: dimension 0 is the van der Corput sequence (the identity matrix); dimensions
// 1..4 use the primitive polynomials and initial direction numbers m₁..m_s of dimensions 2..5 of
// Joe & Kuo's table new-joe-kuo-6.21201 (Joe & Kuo 2008, "Constructing Sobol sequences with
// better two-dimensional projections"); later direction numbers follow Bratley & Fox's recurrence
//   m_k = 2a₁m_{k−1} ⊕ 4a₂m_{k−2} ⊕ … ⊕ 2^{s−1}a_{s−1}m_{k−s+1} ⊕ 2^s m_{k−s} ⊕ m_{k−s},
// and v_k = m_k / 2^k. Point i is the XOR of the v_k of the set bits of i (direct order, not Gray
// code order: any 2^m-aligned block of indices holds the same points either way).
//
// Scrambling: Owen's nested uniform scrambling flips bit k of a coordinate (from the most
// significant) by a random function of the bits above it. Laine & Karras (2011, "Stratified
// sampling for stochastic transparency") realise such a flip pattern with a hash on the
// bit-reversed value in which each bit only depends on the bits below it (adds and multiplies by
// even constants carry upward only); Burley (2020, "Practical hash-based Owen scrambling") uses it
// with a per-dimension seed. Any such function is a nested scramble, so it keeps the (0,m,2)-net
// property of every 2^m-aligned block of Sobol points exactly.
#pragma once

#include <array>
#include <cstdint>

namespace blursim::raster {

inline constexpr unsigned sobol_dimensions = 5;
inline constexpr unsigned sobol_bits = 32;

namespace detail {

struct SobolPolynomial {
  unsigned degree;     // s
  std::uint32_t a;     // the inner coefficients a₁..a_{s−1}, a₁ the most significant bit
  std::uint32_t m[3];  // the initial direction numbers m₁..m_s
};

// new-joe-kuo-6.21201, dimensions 2..5 (d, s, a, m_i):
//   2 1 0 1 / 3 2 1 1 3 / 4 3 1 1 3 1 / 5 3 2 1 1 1
inline constexpr SobolPolynomial joe_kuo_dimensions[sobol_dimensions - 1] = {
    {1, 0, {1, 0, 0}},
    {2, 1, {1, 3, 0}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
};

using SobolMatrices = std::array<std::array<std::uint32_t, sobol_bits>, sobol_dimensions>;

// Column k of dimension d is v_{k+1} as a 32-bit fraction (the weight of index bit k).
constexpr SobolMatrices make_sobol_matrices() {
  SobolMatrices v{};
  for (unsigned k = 0; k < sobol_bits; ++k) v[0][k] = 1u << (sobol_bits - 1 - k);
  for (unsigned d = 1; d < sobol_dimensions; ++d) {
    const SobolPolynomial& p = joe_kuo_dimensions[d - 1];
    std::uint32_t m[sobol_bits + 1] = {};  // m[1..32]
    for (unsigned k = 1; k <= p.degree; ++k) m[k] = p.m[k - 1];
    for (unsigned k = p.degree + 1; k <= sobol_bits; ++k) {
      std::uint32_t mk = m[k - p.degree] ^ (m[k - p.degree] << p.degree);
      for (unsigned j = 1; j < p.degree; ++j) {
        if ((p.a >> (p.degree - 1 - j)) & 1u) mk ^= m[k - j] << j;
      }
      m[k] = mk;
    }
    for (unsigned k = 1; k <= sobol_bits; ++k) v[d][k - 1] = m[k] << (sobol_bits - k);
  }
  return v;
}

inline constexpr SobolMatrices sobol_matrices = make_sobol_matrices();

}  // namespace detail

// Dimension `dim` (< sobol_dimensions) of Sobol point `index`, as a 32-bit fraction of 1.
constexpr std::uint32_t sobol_uint(std::uint32_t index, unsigned dim) {
  std::uint32_t x = 0;
  for (unsigned k = 0; index != 0; ++k, index >>= 1) {
    if (index & 1u) x ^= detail::sobol_matrices[dim][k];
  }
  return x;
}

constexpr std::uint32_t reverse_bits32(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Owen scrambling of a 32-bit fraction with a 32-bit seed (the Laine–Karras hash, in the
// bit-reversed domain where "the bits above" become "the bits below"). A bijection for each seed.
constexpr std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
  x = reverse_bits32(x);
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return reverse_bits32(x);
}

}  // namespace blursim::raster
