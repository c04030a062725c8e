#include <gmock/gmock.h>

#include <cmath>
#include <limits>

#include "models/common/errors.hpp"
#include "sim/kernel/clock_domain.hpp"

namespace blursim::kernel {
namespace {

// The definition, by brute force in 128-bit arithmetic: cycle c starts at floor(c · 10^9 / f_kHz).
__extension__ using U128 = unsigned __int128;
Time reference_time_of(const ClockDomain& d, Cycle c) {
  return static_cast<Time>(U128{c} * kPicosecondsPerMillisecond / d.khz());
}

TEST(ClockDomain, WholePicosecondPeriods) {
  const ClockDomain ghz("core", 1000.0);
  EXPECT_EQ(ghz.khz(), 1'000'000u);
  EXPECT_EQ(ghz.time_of(0), 0u);
  EXPECT_EQ(ghz.time_of(7), 7000u);
  EXPECT_EQ(ghz.cycle_at(6999), 6u);
  EXPECT_EQ(ghz.cycle_at(7000), 7u);
  EXPECT_EQ(ghz.next_edge(7000), 7u);
  EXPECT_EQ(ghz.next_edge(7001), 8u);
  EXPECT_DOUBLE_EQ(ghz.period_ps(), 1000.0);
  const ClockDomain slow("mem", 400.0);
  EXPECT_EQ(slow.time_of(3), 7500u);
  EXPECT_DOUBLE_EQ(slow.period_ps(), 2500.0);
}

TEST(ClockDomain, FractionalPeriodsNeverDrift) {
  const ClockDomain d("shader", 1500.0);  // 666.67 ps
  EXPECT_EQ(d.time_of(3), 2000u);
  EXPECT_EQ(d.time_of(1), 666u);
  EXPECT_EQ(d.time_of(2), 1333u);
  // 3·10^12 cycles at 1.5 GHz are exactly 2 s.
  EXPECT_EQ(d.time_of(3'000'000'000'000ull), 2'000'000'000'000'000ull);
  EXPECT_EQ(d.cycle_at(2'000'000'000'000'000ull), 3'000'000'000'000ull);
  EXPECT_EQ(d.next_edge(2'000'000'000'000'001ull), 3'000'000'000'001ull);
}

// cycle_at and next_edge invert time_of at and around every edge, for whole and fractional
// periods, near 0 and near 10^18 ps (about 12 simulated days).
TEST(ClockDomain, ConversionsInvertEachOther) {
  for (const double mhz : {1000.0, 400.0, 1500.0, 1266.5, 333.333, 0.001, 1e6, 999999.999}) {
    const ClockDomain d("d", mhz);
    for (const Cycle base : {Cycle{0}, d.khz() * 999'999'937 + 12'345}) {
      for (Cycle c = base; c < base + 2000; ++c) {
        const Time t = d.time_of(c);
        ASSERT_EQ(t, reference_time_of(d, c)) << mhz << " MHz, cycle " << c;
        ASSERT_EQ(d.cycle_at(t), c) << mhz << " MHz, cycle " << c;
        ASSERT_EQ(d.next_edge(t), c) << mhz << " MHz, cycle " << c;
        const Time next = d.time_of(c + 1);
        ASSERT_GT(next, t);
        ASSERT_EQ(d.cycle_at(next - 1), c) << mhz << " MHz, cycle " << c;
        ASSERT_EQ(d.next_edge(t + 1), c + 1) << mhz << " MHz, cycle " << c;
      }
    }
  }
}

TEST(ClockDomain, FrequencyIsRoundedToWholeKilohertz) {
  EXPECT_EQ(ClockDomain("d", 1266.5).khz(), 1'266'500u);
  EXPECT_EQ(ClockDomain("d", 333.3333).khz(), 333'333u);
  EXPECT_DOUBLE_EQ(ClockDomain("d", 1266.5).mhz(), 1266.5);
}

TEST(ClockDomain, OutOfRangeFrequenciesAreUsageErrors) {
  for (const double mhz : {0.0, -5.0, 1e6 + 1.0, 0.0001, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(ClockDomain("core", mhz), UsageError) << mhz;
  }
  try {
    ClockDomain("core", 0.0);
  } catch (const UsageError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("'core'"));
  }
}

TEST(ClockDomain, MillisecondsOfTheTimeBase) {
  const ClockDomain d("core", 1000.0);
  EXPECT_DOUBLE_EQ(milliseconds(d.time_of(1'000'000)), 1.0);
  EXPECT_DOUBLE_EQ(milliseconds(2'500'000'000ull), 2.5);
}

}  // namespace
}  // namespace blursim::kernel
