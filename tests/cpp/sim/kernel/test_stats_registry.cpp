#include <gmock/gmock.h>

#include <cmath>
#include <limits>

#include "models/common/errors.hpp"
#include "sim/kernel/stats.hpp"

namespace blursim::stats {
namespace {

TEST(Registry, CountersAre64Bit) {
  Registry r;
  auto& c = r.counter("cache.hits", "lookups", "hits");
  c.add(std::uint64_t{1} << 40);
  c.add(std::uint64_t{1} << 40);
  ++c;
  EXPECT_EQ(r.get_counter("cache.hits").value(), (std::uint64_t{1} << 41) + 1);
}

TEST(Registry, ReferencesStayValidAsMoreAreRegistered) {
  Registry r;
  auto& first = r.counter("a.first", "1", "x");
  for (int i = 0; i < 1000; ++i) r.counter("b.c" + std::to_string(i), "1", "x");
  first.add(7);
  EXPECT_EQ(r.get_counter("a.first").value(), 7u);
}

TEST(Registry, DuplicateOrClashingNamesAreProgrammingErrors) {
  Registry r;
  r.counter("cache.hits", "1", "x");
  EXPECT_THROW(r.counter("cache.hits", "1", "x"), InternalError);
  EXPECT_THROW(r.value("cache.hits.rate", "1", "x"), InternalError);  // leaf used as a group
  EXPECT_THROW(r.value("cache", "1", "x"), InternalError);            // group used as a leaf
  EXPECT_THROW(r.value("bad..name", "1", "x"), InternalError);
  EXPECT_NO_THROW(r.value("cache.hit_rate", "1", "x"));
}

TEST(Registry, WrongKindOrMissingNameThrows) {
  Registry r;
  r.counter("x.y", "1", "d");
  EXPECT_THROW(r.get_value("x.y"), InternalError);
  EXPECT_THROW(r.get_counter("x.z"), InternalError);
}

TEST(Distribution, MatchesBruteForceMoments) {
  Distribution d;
  const std::vector<double> xs = {1.0, 2.0, 2.0, 5.0, 10.0};
  for (double x : xs) d.sample(x);
  double mean = 0.0;
  for (double x : xs) mean += x / 5.0;
  double var = 0.0;
  for (double x : xs) var += (x - mean) * (x - mean) / 4.0;
  EXPECT_EQ(d.count(), 5u);
  EXPECT_DOUBLE_EQ(d.mean(), mean);
  EXPECT_NEAR(d.stddev(), std::sqrt(var), 1e-12);
  EXPECT_EQ(d.min(), 1.0);
  EXPECT_EQ(d.max(), 10.0);
}

TEST(Distribution, WeightsCountAsRepeatedSamples) {
  Distribution a, b;
  a.sample(3.0, 4);
  for (int i = 0; i < 4; ++i) b.sample(3.0);
  EXPECT_EQ(a.count(), b.count());
  EXPECT_EQ(a.sum(), b.sum());
}

TEST(Histogram, BucketsUnderflowOverflowAndNaN) {
  Histogram h(1.0, 5.0, 4);
  for (double v : {0.5, 1.0, 1.99, 2.0, 4.999, 5.0, 100.0}) h.sample(v);
  h.sample(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(h.buckets(), (std::vector<std::uint64_t>{2, 1, 0, 1}));
  EXPECT_EQ(h.underflow(), 2u);  // 0.5 and NaN
  EXPECT_EQ(h.overflow(), 2u);
  EXPECT_THROW(Histogram(1.0, 1.0, 3), InternalError);
}

}  // namespace
}  // namespace blursim::stats
