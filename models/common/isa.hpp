// The instruction sets of blursim's hand-vectorised paths (the batch coverage test, the skip
// test, the sample pattern's hash and lens warp), narrowest first; a path for a narrower level
// also runs at every wider one (the AVX2 skip test at avx512, say). A run uses the widest its CPU
// has, or a narrower one when asked (`blursim run --isa`), so that a test can check what every path
// is built to give: the same integers and the same float operations, hence bit-identical results.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string_view>

namespace blursim {

enum class Isa : std::uint8_t { sse2, avx, avx2, avx512 };

inline constexpr Isa kAllIsas[] = {Isa::sse2, Isa::avx, Isa::avx2, Isa::avx512};
inline constexpr Isa kWidestIsa = Isa::avx512;

constexpr std::string_view isa_name(const Isa isa) {
  switch (isa) {
    case Isa::sse2:
      return "sse2";
    case Isa::avx:
      return "avx";
    case Isa::avx2:
      return "avx2";
    case Isa::avx512:
      return "avx512";
  }
  return "?";
}

constexpr std::optional<Isa> parse_isa(const std::string_view name) {
  for (const Isa isa : kAllIsas)
    if (isa_name(isa) == name) return isa;
  return std::nullopt;
}

// The widest this CPU runs: a level holds every feature its paths are compiled for. x86-64 always
// has SSE2; avx2 is AVX2 with popcnt (the skip test) and FMA (the lens warp); avx512 is AVX-512
// F, DQ, BW and VL (the batch coverage test) on top of that.
inline Isa detected_isa() {
  static const Isa detected = [] {
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt") &&
                      __builtin_cpu_supports("fma");
    if (avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
      return Isa::avx512;
    if (avx2) return Isa::avx2;
    if (__builtin_cpu_supports("avx")) return Isa::avx;
    return Isa::sse2;
  }();
  return detected;
}

namespace detail {
inline std::atomic<Isa> isa_limit{kWidestIsa};
}  // namespace detail

// The paths at most `isa` from now on (a limit above the CPU's is the CPU's).
inline void limit_isa(const Isa isa) {
  detail::isa_limit.store(isa, std::memory_order_relaxed);
}

// What the vectorised paths run: the CPU's widest within the limit.
inline Isa active_isa() {
  const Isa limit = detail::isa_limit.load(std::memory_order_relaxed);
  const Isa cpu = detected_isa();
  return limit < cpu ? limit : cpu;
}

}  // namespace blursim
