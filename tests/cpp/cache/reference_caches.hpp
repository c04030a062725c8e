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
//   plru       follow the bits (0 left, 1 right), taking the other child where the pointed
//              subtree holds no way of the set (a fully associative cache's tree is padded to a
//              power of two); an access points the bits on its path away from it
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <deque>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include "models/cache/memo_cache.hpp"
#include "models/common/split_mix64.hpp"

namespace blursim::test {

class ReferenceCache {
 public:
  explicit ReferenceCache(const MemoCacheConfig& c)
      : policy_(c.policy),
        sets_(c.ways == 0 ? 1 : c.capacity / c.ways),
        ways_(c.ways == 0 ? c.capacity : c.ways),
        leaves_(std::bit_ceil(ways_)),
        slots_(sets_, std::vector<std::optional<QuadKey>>(ways_)),
        recency_(sets_),
        arrivals_(sets_),
        plru_bits_(sets_, std::vector<bool>(leaves_, false)),
        rng_(c.seed) {}

  Outcome lookup(const QuadKey& key) {
    const std::uint32_t set = static_cast<std::uint32_t>(quad_key_hash(key) % sets_);
    auto& ways = slots_[set];
    for (std::uint32_t w = 0; w < ways_; ++w) {
      if (ways[w] == key) {
        touch(set, w, key);
        ++counters.lookups;
        ++counters.hits;
        return Outcome::hit;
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
    return Outcome::miss;
  }

  MemoCacheCounters counters;

 private:
  bool valid(std::uint32_t set, std::uint32_t way) const {
    return way < ways_ && slots_[set][way].has_value();
  }
  std::uint32_t way_of(std::uint32_t set, const QuadKey& key) const {
    for (std::uint32_t w = 0; w < ways_; ++w) {
      if (slots_[set][w] == key) return w;
    }
    return ways_;
  }

  void touch(std::uint32_t set, std::uint32_t way, const QuadKey& key) {
    recency_[set].remove(key);
    recency_[set].push_front(key);
    point_away(set, way);
  }
  void forget(std::uint32_t set, const QuadKey& key) {
    recency_[set].remove(key);
    arrivals_[set].erase(std::find(arrivals_[set].begin(), arrivals_[set].end(), key));
  }

  // PLRU bits: node n (1 <= n < leaves) covers leaves [lo, hi); bit true = victim on the right.
  void point_away(std::uint32_t set, std::uint32_t way) {
    std::uint32_t node = 1, lo = 0, hi = leaves_;
    while (hi - lo > 1) {
      const std::uint32_t mid = (lo + hi) / 2;
      const bool left = way < mid;
      plru_bits_[set][node] = left;
      node = 2 * node + (left ? 0 : 1);
      (left ? hi : lo) = mid;
    }
  }
  bool any_valid(std::uint32_t set, std::uint32_t lo, std::uint32_t hi) const {
    for (std::uint32_t w = lo; w < hi; ++w) {
      if (valid(set, w)) return true;
    }
    return false;
  }

  std::uint32_t victim(std::uint32_t set) {
    if (policy_ == "lru") {
      for (auto it = recency_[set].rbegin(); it != recency_[set].rend(); ++it) {
        const std::uint32_t w = way_of(set, *it);
        if (valid(set, w)) return w;
      }
    } else if (policy_ == "fifo") {
      for (const QuadKey& k : arrivals_[set]) {
        const std::uint32_t w = way_of(set, k);
        if (valid(set, w)) return w;
      }
    } else if (policy_ == "random") {
      std::vector<std::uint32_t> candidates;
      for (std::uint32_t w = 0; w < ways_; ++w) {
        if (valid(set, w)) candidates.push_back(w);
      }
      return candidates[rng_.next() % candidates.size()];
    } else if (policy_ == "plru") {
      std::uint32_t node = 1, lo = 0, hi = leaves_;
      while (hi - lo > 1) {
        const std::uint32_t mid = (lo + hi) / 2;
        bool right = plru_bits_[set][node];
        if (right ? !any_valid(set, mid, hi) : !any_valid(set, lo, mid)) right = !right;
        node = 2 * node + (right ? 1 : 0);
        (right ? lo : hi) = mid;
      }
      return lo;
    }
    return ways_;
  }

  std::string policy_;
  std::uint32_t sets_, ways_, leaves_;
  std::vector<std::vector<std::optional<QuadKey>>> slots_;
  std::vector<std::list<QuadKey>> recency_;    // front = most recent
  std::vector<std::deque<QuadKey>> arrivals_;  // front = oldest
  std::vector<std::vector<bool>> plru_bits_;
  SplitMix64 rng_;
};

}  // namespace blursim::test
