// Pending entries (MODEL.md §6): hits on them shade nothing new, they are never evicted, and a
// set full of them stalls without changing any state.
#include <gtest/gtest.h>

#include <stdexcept>

#include "models/cache/memo_cache.hpp"

namespace blursim {
namespace {

MemoCacheConfig config(std::uint32_t capacity, std::uint32_t ways,
                       ReplacementPolicyKind policy = ReplacementPolicyKind::lru) {
  MemoCacheConfig c;
  c.capacity = capacity;
  c.ways = ways;
  c.policy = policy;
  return c;
}

constexpr QuadKey a{0, 0, 0, 0}, b{0, 0, 1, 0}, c{0, 0, 2, 0}, d{0, 0, 3, 0};

TEST(MemoCachePending, MissThenHitPendingThenHit) {
  MemoCache cache(config(4, 0));
  EXPECT_EQ(cache.lookup(a), Outcome::miss);
  EXPECT_EQ(cache.state(a), EntryState::pending);
  EXPECT_EQ(cache.pending(), 1u);
  EXPECT_EQ(cache.lookup(a), Outcome::hit_pending);
  cache.fill(a);
  EXPECT_EQ(cache.state(a), EntryState::valid);
  EXPECT_EQ(cache.pending(), 0u);
  EXPECT_EQ(cache.lookup(a), Outcome::hit);
  const MemoCacheCounters& n = cache.counters();
  EXPECT_EQ(n.lookups, 3u);
  EXPECT_EQ(n.misses, 1u);
  EXPECT_EQ(n.hits_pending, 1u);
  EXPECT_EQ(n.hits, 1u);
  EXPECT_EQ(n.fills, 1u);
}

TEST(MemoCachePending, PendingEntriesAreNeverEvicted) {
  for (const auto policy : {ReplacementPolicyKind::lru, ReplacementPolicyKind::fifo,
                            ReplacementPolicyKind::random, ReplacementPolicyKind::tree_plru}) {
    MemoCache cache(config(2, 0, policy));
    ASSERT_EQ(cache.lookup(a), Outcome::miss);  // oldest and least recent, but pending
    ASSERT_EQ(cache.lookup(b), Outcome::miss);
    cache.fill(b);
    EXPECT_EQ(cache.lookup(c), Outcome::miss) << to_string(policy);
    EXPECT_EQ(cache.state(a), EntryState::pending) << to_string(policy);
    EXPECT_EQ(cache.state(b), EntryState::empty) << to_string(policy);
    EXPECT_EQ(cache.counters().evictions, 1u);
  }
}

TEST(MemoCachePending, SetFullOfPendingStallsWithoutChangingState) {
  for (const auto policy : {ReplacementPolicyKind::lru, ReplacementPolicyKind::fifo,
                            ReplacementPolicyKind::random, ReplacementPolicyKind::tree_plru}) {
    MemoCache cache(config(2, 0, policy));
    ASSERT_EQ(cache.lookup(a), Outcome::miss);
    ASSERT_EQ(cache.lookup(b), Outcome::miss);
    const MemoCacheCounters before = cache.counters();
    EXPECT_EQ(cache.lookup(c), Outcome::stall);
    EXPECT_EQ(cache.lookup(c), Outcome::stall);
    EXPECT_EQ(cache.state(c), EntryState::empty);
    EXPECT_EQ(cache.state(a), EntryState::pending);
    EXPECT_EQ(cache.state(b), EntryState::pending);
    MemoCacheCounters expected = before;
    expected.stalls += 2;  // and nothing else: a stall is retried, it is not a lookup
    EXPECT_EQ(cache.counters(), expected);
    // Hits still go through while the set is stalled.
    EXPECT_EQ(cache.lookup(a), Outcome::hit_pending);
    cache.fill(a);
    EXPECT_EQ(cache.lookup(c), Outcome::miss);
    EXPECT_EQ(cache.state(a), EntryState::empty);
    EXPECT_EQ(cache.state(b), EntryState::pending);
  }
}

TEST(MemoCachePending, StallIsPerSet) {
  // Direct-mapped: a pending entry stalls only the keys of its own set.
  MemoCache cache(config(64, 1));
  ASSERT_EQ(cache.lookup(a), Outcome::miss);
  auto find_key = [&](bool in_same_set) {
    for (std::int32_t q = 0;; ++q) {
      const QuadKey k{0, 1, q, 0};
      if ((cache.set_of(k) == cache.set_of(a)) == in_same_set) return k;
    }
  };
  const QuadKey same = find_key(true), other = find_key(false);
  EXPECT_EQ(cache.lookup(same), Outcome::stall);
  EXPECT_EQ(cache.lookup(other), Outcome::miss);
}

TEST(MemoCachePending, FillOfAKeyThatIsNotPendingIsAnError) {
  MemoCache cache(config(4, 0));
  EXPECT_THROW(cache.fill(a), std::logic_error);  // absent
  cache.lookup(a);
  cache.fill(a);
  EXPECT_THROW(cache.fill(a), std::logic_error);  // already valid
}

TEST(MemoCachePending, FunctionalModeFillsAtOnceAndNeverStalls) {
  MemoCacheConfig cfg = config(1, 0);
  cfg.functional = true;
  MemoCache cache(cfg);
  EXPECT_EQ(cache.lookup(a), Outcome::miss);
  EXPECT_EQ(cache.state(a), EntryState::valid);
  EXPECT_EQ(cache.lookup(a), Outcome::hit);
  EXPECT_EQ(cache.lookup(b), Outcome::miss);
  EXPECT_EQ(cache.lookup(c), Outcome::miss);
  EXPECT_EQ(cache.lookup(d), Outcome::miss);
  EXPECT_EQ(cache.counters().evictions, 3u);
  EXPECT_EQ(cache.counters().stalls, 0u);
  EXPECT_EQ(cache.pending(), 0u);
}

TEST(MemoCachePending, ClearEmptiesEntriesAndKeepsCounters) {
  MemoCache cache(config(4, 2, ReplacementPolicyKind::tree_plru));
  cache.lookup(a);
  cache.lookup(b);
  cache.fill(b);
  cache.clear();
  EXPECT_EQ(cache.pending(), 0u);
  EXPECT_EQ(cache.occupied(), 0u);
  EXPECT_EQ(cache.state(a), EntryState::empty);
  EXPECT_EQ(cache.counters().misses, 2u);
  EXPECT_EQ(cache.lookup(b), Outcome::miss);
  cache.reset_counters();
  EXPECT_EQ(cache.counters(), MemoCacheCounters{});
}

}  // namespace
}  // namespace blursim
