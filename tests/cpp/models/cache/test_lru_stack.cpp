// The one-pass stack of LRU caches against a brute-force LRU cache of each of its capacities:
// every lookup's outcome in every capacity, the counters (evictions included) at every step, and
// slots that stay with their key for as long as any cache holds it.
#include <gtest/gtest.h>

#include <string>
#include <unordered_map>
#include <vector>

#include "models/cache/lru_stack.hpp"
#include "models/common/errors.hpp"
#include "tests/cpp/models/cache/access_streams.hpp"
#include "tests/cpp/models/cache/reference_caches.hpp"

namespace blursim {
namespace {

struct Case {
  std::string name;
  std::vector<std::uint32_t> capacities;
  std::vector<cache::QuadKey> stream;
};

std::vector<Case> cases() {
  return {
      {"one_capacity_of_one", {1}, test::recency_stream(3000, 6, 3, 50, 1)},
      {"consecutive_small", {1, 2, 3, 4}, test::recency_stream(5000, 12, 6, 70, 2)},
      {"uneven", {3, 7, 40, 41, 300}, test::recency_stream(20000, 900, 400, 80, 3)},
      {"powers_of_two_raster",
       {16, 32, 64, 128, 256, 512, 1024},
       test::raster_stream(40, 128, 8, 3, 4)},
      {"uniform_beyond_largest", {8, 64, 100}, test::uniform_stream(20000, 400, 5)},
      {"never_fills", {500, 1000}, test::uniform_stream(3000, 200, 6)},
  };
}

class LruStackAgainstReference : public ::testing::TestWithParam<Case> {};

TEST_P(LruStackAgainstReference, EveryCapacityLookupForLookup) {
  const Case& c = GetParam();
  cache::LruStack stack(c.capacities);
  std::vector<test::ReferenceCache> references;
  for (const std::uint32_t capacity : c.capacities)
    references.emplace_back(cache::MemoCacheConfig{capacity, 0, "lru", 0});
  std::unordered_map<cache::QuadKey, std::uint32_t> last_slot;
  std::uint64_t hits_anywhere = 0;
  for (std::size_t i = 0; i < c.stream.size(); ++i) {
    const cache::QuadKey& key = c.stream[i];
    const cache::LruStack::Access a = stack.access(key);
    ASSERT_LT(a.slot, stack.slots()) << "lookup " << i;
    bool hit_somewhere = false;
    for (std::uint32_t level = 0; level < c.capacities.size(); ++level) {
      const bool hit = references[level].lookup(key) == cache::Outcome::hit;
      ASSERT_EQ(cache::LruStack::hit(a, level), hit)
          << "lookup " << i << ", capacity " << c.capacities[level];
      ASSERT_EQ(stack.counters(level), references[level].counters)
          << "lookup " << i << ", capacity " << c.capacities[level];
      hit_somewhere = hit_somewhere || hit;
    }
    if (hit_somewhere) {
      // A cache that hits filled its data at the key's slot when it last missed it.
      ASSERT_EQ(a.slot, last_slot.at(key)) << "lookup " << i;
      ++hits_anywhere;
    }
    last_slot[key] = a.slot;
  }
  EXPECT_GT(hits_anywhere, 0u) << "the stream never hits: it tests nothing";
}

std::string case_name(const ::testing::TestParamInfo<Case>& param) {
  return param.param.name;
}

INSTANTIATE_TEST_SUITE_P(Streams, LruStackAgainstReference, ::testing::ValuesIn(cases()),
                         case_name);

TEST(LruStack, EvictionsStartOnlyOnceTheCapacityIsFull) {
  cache::LruStack stack({2, 4});
  for (std::uint32_t k = 0; k < 4; ++k) stack.access(cache::QuadKey{0, 0, static_cast<int>(k), 0});
  EXPECT_EQ(stack.counters(0).evictions, 2u);  // keys 2 and 3 each pushed one out
  EXPECT_EQ(stack.counters(1).evictions, 0u);
  EXPECT_EQ(stack.counters(1).misses, 4u);
}

TEST(LruStack, RejectsCapacitiesOutOfOrderOrRange) {
  EXPECT_THROW(cache::LruStack({}), InternalError);
  EXPECT_THROW(cache::LruStack({0, 4}), InternalError);
  EXPECT_THROW(cache::LruStack({4, 4}), InternalError);
  EXPECT_THROW(cache::LruStack({8, 4}), InternalError);
  EXPECT_THROW(cache::LruStack({cache::MemoCacheConfig::max_capacity + 1}), InternalError);
}

}  // namespace
}  // namespace blursim
