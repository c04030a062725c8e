// Full-key tags, determinism, and capacity 2^20.
#include <gtest/gtest.h>

#include <unordered_map>
#include <vector>

#include "models/cache/key_index.hpp"
#include "models/cache/memo_cache.hpp"
#include "tests/cpp/models/cache/access_streams.hpp"
#include "tests/cpp/models/cache/cache_driver.hpp"

namespace blursim {
namespace {

TEST(MemoCacheTags, KeysSharingASetNeverAlias) {
  cache::MemoCacheConfig cfg;
  cfg.capacity = 64;
  cfg.ways = 1;
  cache::MemoCache cache(cfg);
  // Collect keys differing in one field each that land in one set.
  const cache::QuadKey first{3, 5, 7, 9};
  std::vector<cache::QuadKey> same_set{first};
  for (std::uint32_t i = 1; same_set.size() < 5; ++i) {
    const auto s = static_cast<std::int32_t>(i);
    for (const cache::QuadKey k :
         {cache::QuadKey{3 + i, 5, 7, 9}, cache::QuadKey{3, 5 + i, 7, 9},
          cache::QuadKey{3, 5, 7 + s, 9}, cache::QuadKey{3, 5, 7, 9 + s}}) {
      if (cache.set_of(k) == cache.set_of(first) && same_set.size() < 5) same_set.push_back(k);
    }
  }
  for (int round = 0; round < 3; ++round) {
    for (const cache::QuadKey& k : same_set) EXPECT_EQ(cache.lookup(k), cache::Outcome::miss);
  }
  EXPECT_EQ(cache.counters().hits, 0u);
  EXPECT_EQ(cache.counters().evictions, 3 * same_set.size() - 1);
}

// The key index compares 32 bits of the hash before the key: two keys sharing those bits (found by
// a birthday search) must still be told apart.
TEST(MemoCacheTags, KeysWithEqualHashTagsNeverAlias) {
  std::unordered_map<std::uint32_t, cache::QuadKey> seen;
  cache::QuadKey first, second;
  for (std::int32_t i = 0;; ++i) {
    const cache::QuadKey k{1, 2, i, -i};
    const auto [it, fresh] =
        seen.emplace(static_cast<std::uint32_t>(cache::quad_key_hash(k) >> 32), k);
    if (!fresh) {
      first = it->second;
      second = k;
      break;
    }
  }
  ASSERT_NE(first, second);
  cache::MemoCacheConfig cfg;
  cfg.capacity = 8;
  cache::MemoCache cache(cfg);
  EXPECT_EQ(cache.lookup(first), cache::Outcome::miss);
  EXPECT_EQ(cache.lookup(second), cache::Outcome::miss);
  EXPECT_EQ(cache.lookup(first), cache::Outcome::hit);
  EXPECT_EQ(cache.lookup(second), cache::Outcome::hit);
  // Evicting one leaves the other findable (backward shift over equal tags).
  for (std::int32_t i = 0; i < 7; ++i) cache.lookup(cache::QuadKey{9, 9, i, 0});
  EXPECT_FALSE(cache.contains(first));
  EXPECT_TRUE(cache.contains(second));
}

TEST(MemoCacheTags, FullyAssociativeHoldsDistinctKeysApart) {
  cache::MemoCacheConfig cfg;
  cfg.capacity = 5;
  cache::MemoCache cache(cfg);
  const std::vector<cache::QuadKey> keys = {
      {0, 0, 0, 0}, {1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  for (const cache::QuadKey& k : keys) EXPECT_EQ(cache.lookup(k), cache::Outcome::miss);
  for (const cache::QuadKey& k : keys) EXPECT_EQ(cache.lookup(k), cache::Outcome::hit);
}

TEST(MemoCacheDeterminism, RandomPolicyDependsOnlyOnSeedAndStream) {
  const std::vector<cache::QuadKey> stream = test::uniform_stream(20000, 300, 99);
  auto run = [&](std::uint64_t seed) {
    cache::MemoCacheConfig cfg;
    cfg.capacity = 128;
    cfg.ways = 16;
    cfg.policy = "random";
    cfg.seed = seed;
    cache::MemoCache cache(cfg);
    return test::drive(cache, stream);
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(MemoCacheCapacity, MillionQuadsFullyAssociative) {
  cache::MemoCacheConfig cfg;
  cfg.capacity = 1u << 20;
  cache::MemoCache cache(cfg);
  const std::uint32_t extra = 1000;
  for (std::uint32_t i = 0; i < cfg.capacity + extra; ++i) {
    ASSERT_EQ(cache.lookup(cache::QuadKey{0, i / 256, static_cast<std::int32_t>(i % 16),
                                          static_cast<std::int32_t>((i / 16) % 16)}),
              cache::Outcome::miss);
  }
  EXPECT_EQ(cache.counters().evictions, extra);
  // LRU: the oldest `extra` keys left, the next one is still there.
  EXPECT_FALSE(cache.contains(cache::QuadKey{0, 0, 0, 0}));
  EXPECT_TRUE(cache.contains(cache::QuadKey{0, extra / 256, static_cast<std::int32_t>(extra % 16),
                                            static_cast<std::int32_t>((extra / 16) % 16)}));
}

// The key index on its own, at a table size where probe runs wrap around the end.
TEST(KeyIndex, InsertEraseFindAgainstBruteForce) {
  const std::uint32_t entries = 6;  // table of 16 slots
  std::vector<cache::QuadKey> keys(entries);
  std::vector<bool> present(entries, false);
  cache::KeyIndex index(entries);
  SplitMix64 rng(7);
  for (int step = 0; step < 20000; ++step) {
    const auto e = static_cast<std::uint32_t>(rng.next() % entries);
    if (present[e]) {
      index.erase(cache::quad_key_hash(keys[e]), e);
      present[e] = false;
    } else {
      keys[e] = test::pool_key(rng.next() % 40);
      bool duplicate = false;
      for (std::uint32_t o = 0; o < entries; ++o) duplicate |= present[o] && keys[o] == keys[e];
      if (duplicate) continue;
      index.insert(cache::quad_key_hash(keys[e]), e);
      present[e] = true;
    }
    for (std::uint32_t o = 0; o < entries; ++o) {
      if (present[o]) {
        ASSERT_EQ(index.find(keys[o], cache::quad_key_hash(keys[o]), keys), o) << step;
      }
    }
    const cache::QuadKey absent{77, 77, 77, 77};
    ASSERT_EQ(index.find(absent, cache::quad_key_hash(absent), keys), cache::KeyIndex::none);
  }
}

}  // namespace
}  // namespace blursim
