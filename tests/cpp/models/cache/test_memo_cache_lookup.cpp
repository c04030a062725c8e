// Hits and misses (MODEL.md §6): a miss allocates its key at once, into an empty way while the set
// has one, else in place of the policy's victim.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "models/cache/memo_cache.hpp"

namespace blursim {
namespace {

cache::MemoCacheConfig config(std::uint32_t capacity, std::uint32_t ways,
                              const std::string& policy = "lru") {
  cache::MemoCacheConfig c;
  c.capacity = capacity;
  c.ways = ways;
  c.policy = policy;
  return c;
}

constexpr cache::QuadKey a{0, 0, 0, 0}, b{0, 0, 1, 0}, c{0, 0, 2, 0}, d{0, 0, 3, 0};

TEST(MemoCacheLookup, MissThenHit) {
  cache::MemoCache cache(config(4, 0));
  EXPECT_EQ(cache.lookup(a), cache::Outcome::miss);
  EXPECT_TRUE(cache.contains(a));
  EXPECT_EQ(cache.lookup(a), cache::Outcome::hit);
  const cache::MemoCacheCounters& n = cache.counters();
  EXPECT_EQ(n.lookups, 2u);
  EXPECT_EQ(n.misses, 1u);
  EXPECT_EQ(n.hits, 1u);
  EXPECT_EQ(n.evictions, 0u);
}

TEST(MemoCacheLookup, AMissInAFullSetEvictsOneEntry) {
  cache::MemoCache cache(config(1, 0));
  EXPECT_EQ(cache.lookup(a), cache::Outcome::miss);
  EXPECT_EQ(cache.lookup(a), cache::Outcome::hit);
  EXPECT_EQ(cache.lookup(b), cache::Outcome::miss);
  EXPECT_EQ(cache.lookup(c), cache::Outcome::miss);
  EXPECT_EQ(cache.lookup(d), cache::Outcome::miss);
  EXPECT_FALSE(cache.contains(a));
  EXPECT_TRUE(cache.contains(d));
  EXPECT_EQ(cache.counters().evictions, 3u);
}

TEST(MemoCacheLookup, EvictionIsPerSet) {
  // Direct-mapped: a miss replaces only the entry of its own set.
  cache::MemoCache cache(config(64, 1));
  ASSERT_EQ(cache.lookup(a), cache::Outcome::miss);
  auto find_key = [&](bool in_same_set) {
    for (std::int32_t q = 0;; ++q) {
      const cache::QuadKey k{0, 1, q, 0};
      if ((cache.set_of(k) == cache.set_of(a)) == in_same_set) return k;
    }
  };
  const cache::QuadKey other = find_key(false), same = find_key(true);
  EXPECT_EQ(cache.lookup(other), cache::Outcome::miss);
  EXPECT_TRUE(cache.contains(a));
  EXPECT_EQ(cache.lookup(same), cache::Outcome::miss);
  EXPECT_FALSE(cache.contains(a));
  EXPECT_TRUE(cache.contains(other));
  EXPECT_EQ(cache.counters().evictions, 1u);
}

// The entry of an access is where the key's data lives: a hit names the entry its miss
// allocated (so no entry holds two keys at once) and every entry is below the capacity. Checked
// against the keys the misses wrote, over a long random stream with evictions.
TEST(MemoCacheLookup, AccessNamesTheEntryHoldingTheKey) {
  for (const std::uint32_t ways : {0u, 1u, 4u}) {
    cache::MemoCache memo(config(16, ways));
    std::vector<int> holder(16, -1);  // entry -> the key (qx) it holds, from the misses
    std::uint64_t x = 12345;
    for (int n = 0; n < 5000; ++n) {
      x = x * 6364136223846793005u + 1442695040888963407u;
      const auto qx = static_cast<std::int32_t>((x >> 33) % 40);
      const cache::MemoCache::Access got = memo.access({0, 0, qx, 0});
      ASSERT_LT(got.entry, 16u);
      if (got.outcome == cache::Outcome::hit) {
        ASSERT_EQ(holder[got.entry], qx) << "ways " << ways << " access " << n;
      } else {
        holder[got.entry] = qx;
      }
    }
  }
}

}  // namespace
}  // namespace blursim
