// Brute-force reference models of the memoization cache, written from MODEL.md §6 with the
// simplest containers (linear scans, std::list, std::deque, explicit PLRU bits) and sharing no
// code with models/cache except the key hash that defines the set index and the SplitMix64
// sequence that defines the random choices.
//
// The rules they spell out: a miss takes the lowest empty way of its set; in a full set the policy
// picks the victim:
//   lru        least recently looked-up key
//   fifo       earliest-allocated key
//   random     the k-th way in way order, k = next() mod (number of ways)
//   plru       follow the bits (0 left, 1 right) over a power-of-two number of ways; an access
//              points the bits on its path away from it
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/cache/memo_cache.hpp"
#include "models/common/split_mix64.hpp"

namespace blursim::test {

class ReferenceCache {
 public:
  explicit ReferenceCache(const cache::MemoCacheConfig& c)
      : policy_(c.policy),
        sets_(c.ways == 0 ? 1 : c.capacity / c.ways),
        ways_(c.ways == 0 ? c.capacity : c.ways),
        slots_(sets_, std::vector<std::optional<cache::QuadKey>>(ways_)),
        recency_(sets_),
        arrivals_(sets_),
        plru_bits_(sets_, std::vector<bool>(ways_, false)),
        rng_(c.seed) {}

  cache::Outcome lookup(const cache::QuadKey& key) {
    const std::uint32_t set = static_cast<std::uint32_t>(cache::quad_key_hash(key) % sets_);
    auto& ways = slots_[set];
    for (std::uint32_t w = 0; w < ways_; ++w) {
      if (ways[w] == key) {
        touch(set, w, key);
        ++counters.lookups;
        ++counters.hits;
        return cache::Outcome::hit;
      }
    }
    std::optional<std::uint32_t> way;
    for (std::uint32_t w = 0; w < ways_ && !way; ++w) {
      if (!ways[w]) way = w;
    }
    if (!way) {
      way = victim(set);
      forget(set, *ways[*way]);
      ++counters.evictions;
    }
    ways[*way] = key;
    recency_[set].push_front(key);
    arrivals_[set].push_back(key);
    point_away(set, *way);
    ++counters.lookups;
    ++counters.misses;
    return cache::Outcome::miss;
  }

  cache::MemoCacheCounters counters;

 private:
  std::uint32_t way_of(std::uint32_t set, const cache::QuadKey& key) const {
    for (std::uint32_t w = 0; w < ways_; ++w) {
      if (slots_[set][w] == key) return w;
    }
    return ways_;
  }

  void touch(std::uint32_t set, std::uint32_t way, const cache::QuadKey& key) {
    recency_[set].remove(key);
    recency_[set].push_front(key);
    point_away(set, way);
  }
  void forget(std::uint32_t set, const cache::QuadKey& key) {
    recency_[set].remove(key);
    arrivals_[set].erase(std::find(arrivals_[set].begin(), arrivals_[set].end(), key));
  }

  // PLRU bits: node n (1 <= n < ways) covers ways [lo, hi); bit true = victim on the right.
  // Only plru keeps them: its ways are a power of two, other policies' need not be.
  void point_away(std::uint32_t set, std::uint32_t way) {
    if (policy_ != "plru") return;
    std::uint32_t node = 1, lo = 0, hi = ways_;
    while (hi - lo > 1) {
      const std::uint32_t mid = (lo + hi) / 2;
      const bool left = way < mid;
      plru_bits_[set][node] = left;
      node = 2 * node + (left ? 0 : 1);
      (left ? hi : lo) = mid;
    }
  }
  // Called on a full set only.
  std::uint32_t victim(std::uint32_t set) {
    if (policy_ == "lru") return way_of(set, recency_[set].back());
    if (policy_ == "fifo") return way_of(set, arrivals_[set].front());
    if (policy_ == "random") return static_cast<std::uint32_t>(rng_.next() % ways_);
    if (policy_ == "plru") {
      std::uint32_t node = 1, lo = 0, hi = ways_;
      while (hi - lo > 1) {
        const std::uint32_t mid = (lo + hi) / 2;
        const bool right = plru_bits_[set][node];
        node = 2 * node + (right ? 1 : 0);
        (right ? lo : hi) = mid;
      }
      return lo;
    }
    throw std::invalid_argument("ReferenceCache: no reference for policy " + policy_);
  }

  std::string policy_;
  std::uint32_t sets_, ways_;
  std::vector<std::vector<std::optional<cache::QuadKey>>> slots_;
  std::vector<std::list<cache::QuadKey>> recency_;    // front = most recent
  std::vector<std::deque<cache::QuadKey>> arrivals_;  // front = oldest
  std::vector<std::vector<bool>> plru_bits_;
  SplitMix64 rng_;
};

}  // namespace blursim::test
