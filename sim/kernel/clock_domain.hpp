// Clock domains and the common time base of the discrete-event kernel. Every event is timed in
// integer picoseconds, so units at different clocks share one queue and one order; each domain
// converts between its cycles and picoseconds exactly (integer arithmetic, no accumulated
// rounding), so a 1500 MHz clock is still exactly on time after 10^12 cycles.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace blursim::kernel {

// Picoseconds since the start of the run: 2^64 ps is about 213 days of simulated time.
using Time = std::uint64_t;
// A cycle count or cycle index in one clock domain.
using Cycle = std::uint64_t;

inline constexpr Time kNever = std::numeric_limits<Time>::max();
inline constexpr Cycle kNoCycle = std::numeric_limits<Cycle>::max();
inline constexpr Time kPicosecondsPerMillisecond = 1'000'000'000;

// A clock of a whole number of kHz (a frequency given in MHz is rounded to the nearest kHz).
// Cycle c starts at time_of(c) = floor(c · 10^9 / f_kHz) ps: edges are exact to the picosecond and
// never drift, though a period that is not a whole number of picoseconds makes consecutive cycles
// alternate between the two neighbouring integer lengths.
class ClockDomain {
 public:
  // Throws UsageError unless 0 < mhz <= 10^6 (the picosecond base cannot resolve faster clocks).
  ClockDomain(std::string name, double mhz);

  const std::string& name() const { return name_; }
  std::uint64_t khz() const { return khz_; }
  double mhz() const { return static_cast<double>(khz_) / 1000.0; }
  double period_ps() const {
    return static_cast<double>(kPicosecondsPerMillisecond) / static_cast<double>(khz_);
  }

  // The start of cycle c.
  Time time_of(Cycle c) const {
    if (period_ != 0) return c * period_;
    // c = q·f + r, so c·K/f = q·K + r·K/f with r·K < f·K <= 10^18: no 64-bit overflow.
    const std::uint64_t q = c / khz_, r = c % khz_;
    return q * kPicosecondsPerMillisecond + r * kPicosecondsPerMillisecond / khz_;
  }

  // The cycle in progress at time t: the last c with time_of(c) <= t.
  Cycle cycle_at(Time t) const {
    if (period_ != 0) return t / period_;
    // time_of(c) <= t  <=>  c·K < (t+1)·f  <=>  c <= ((t+1)·f - 1) / K, split as in time_of.
    const std::uint64_t q = (t + 1) / kPicosecondsPerMillisecond;
    const std::uint64_t r = (t + 1) % kPicosecondsPerMillisecond;
    if (r == 0) return q * khz_ - 1;
    return q * khz_ + (r * khz_ - 1) / kPicosecondsPerMillisecond;
  }

  // The first cycle that starts at or after t: the number of cycles begun before t.
  Cycle next_edge(Time t) const {
    if (period_ != 0) return t / period_ + (t % period_ != 0 ? 1 : 0);
    const std::uint64_t q = t / kPicosecondsPerMillisecond, r = t % kPicosecondsPerMillisecond;
    return q * khz_ + (r * khz_ + kPicosecondsPerMillisecond - 1) / kPicosecondsPerMillisecond;
  }

 private:
  std::string name_;
  std::uint64_t khz_;
  std::uint64_t period_;  // ps per cycle when it is a whole number (the fast path), else 0
};

// Milliseconds of simulated time.
inline double milliseconds(Time t) {
  return static_cast<double>(t) / static_cast<double>(kPicosecondsPerMillisecond);
}

}  // namespace blursim::kernel
