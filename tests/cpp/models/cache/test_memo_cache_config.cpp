// Impossible geometries and unknown policies fail at construction, and in validate(), with a
// MemoCacheConfigError (a UsageError: exit code 2) whose message says what and how to fix it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "models/cache/memo_cache.hpp"
#include "models/common/errors.hpp"

namespace blursim {
namespace {

using ::testing::HasSubstr;

std::string construction_error(std::uint32_t capacity, std::uint32_t ways,
                               const std::string& policy = "lru") {
  cache::MemoCacheConfig c;
  c.capacity = capacity;
  c.ways = ways;
  c.policy = policy;
  try {
    cache::MemoCache cache(c);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(MemoCacheConfig, RejectsCapacityOutOfRange) {
  EXPECT_THAT(construction_error(0, 0), HasSubstr("capacity must be between 1 and 1048576"));
  EXPECT_THAT(construction_error((1u << 20) + 1, 0), HasSubstr("capacity must be between"));
}

TEST(MemoCacheConfig, RejectsWaysNotDividingCapacity) {
  EXPECT_THAT(construction_error(1000, 16), HasSubstr("capacity must be a multiple of ways"));
  EXPECT_THAT(construction_error(7, 2), HasSubstr("multiple of ways"));
  EXPECT_THAT(construction_error(4, 8), HasSubstr("ways must not exceed the capacity"));
}

TEST(MemoCacheConfig, TreePlruNeedsPowerOfTwoWays) {
  EXPECT_THAT(construction_error(48, 12, "plru"),
              HasSubstr("memo cache (capacity 48, ways 12): plru (tree pseudo-LRU) needs a "
                        "power-of-two number of ways, not 12"));
  EXPECT_EQ(construction_error(48, 12, "lru"), "");
  // Fully associative: the capacity is the way count.
  EXPECT_THAT(construction_error(7, 0, "plru"), HasSubstr("power-of-two number of ways, not 7"));
  EXPECT_THAT(construction_error(7, 7, "plru"), HasSubstr("power-of-two"));
}

TEST(MemoCacheConfig, ValidateNamesTheSettingAtFault) {
  auto setting_of = [](std::uint32_t capacity, std::uint32_t ways, const std::string& policy) {
    cache::MemoCacheConfig c;
    c.capacity = capacity;
    c.ways = ways;
    c.policy = policy;
    try {
      cache::validate(c);
    } catch (const cache::MemoCacheConfigError& e) {
      return static_cast<int>(e.setting());
    }
    return -1;
  };
  EXPECT_EQ(setting_of(0, 0, "lru"), static_cast<int>(cache::MemoCacheSetting::capacity));
  EXPECT_EQ(setting_of(1000, 16, "plru"), static_cast<int>(cache::MemoCacheSetting::ways));
  EXPECT_EQ(setting_of(48, 12, "plru"), static_cast<int>(cache::MemoCacheSetting::policy));
  EXPECT_EQ(setting_of(64, 4, "LRU"), static_cast<int>(cache::MemoCacheSetting::policy));
  EXPECT_EQ(setting_of(48, 16, "plru"), -1);
}

TEST(MemoCacheConfig, AcceptsExtremeGeometries) {
  for (const char* policy : {"lru", "fifo", "random", "plru"}) {
    EXPECT_EQ(construction_error(1, 0, policy), "");
    EXPECT_EQ(construction_error(1, 1, policy), "");
    EXPECT_EQ(construction_error(1u << 20, 0, policy), "");
    EXPECT_EQ(construction_error(1u << 20, 1, policy), "");
    EXPECT_EQ(construction_error(1u << 20, 1u << 20, policy), "");
  }
}

TEST(MemoCacheConfig, DerivedSetsAndWays) {
  cache::MemoCacheConfig c;
  c.capacity = 1024;
  c.ways = 16;
  EXPECT_EQ(cache::MemoCache(c).sets(), 64u);
  EXPECT_EQ(cache::MemoCache(c).ways(), 16u);
  c.ways = 0;
  EXPECT_EQ(cache::MemoCache(c).sets(), 1u);
  EXPECT_EQ(cache::MemoCache(c).ways(), 1024u);
  c.capacity = 96;  // a set count that is not a power of two: modulo, still in range
  c.ways = 32;
  const cache::MemoCache odd(c);
  EXPECT_EQ(odd.sets(), 3u);
  for (std::int32_t q = 0; q < 100; ++q) EXPECT_LT(odd.set_of(cache::QuadKey{0, 0, q, 0}), 3u);
}

TEST(MemoCacheConfig, UnknownPolicyNamesTheAcceptedOnes) {
  // Names are case-sensitive, as in configs.
  const std::string e = construction_error(64, 4, "LRU");
  EXPECT_THAT(e, HasSubstr("unknown replacement policy 'LRU'"));
  EXPECT_THAT(e, HasSubstr("use one of lru, fifo, random, plru"));
}

}  // namespace
}  // namespace blursim
