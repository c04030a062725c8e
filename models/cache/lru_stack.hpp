// Fully associative LRU memoization caches of several capacities, simulated in one pass: LRU's
// inclusion property (Mattson et al. 1970, "Evaluation techniques for storage hierarchies") says
// that a cache of C quads holds exactly the C most recently looked-up distinct keys, so one
// recency stack of the largest capacity tells, at each lookup, every capacity's outcome at once:
// a hit in each cache at least as large as the key's depth in the stack.
//
// The stack keeps a boundary at every capacity (the entry at depth C − 1) and each entry's level
// (the smallest capacity that holds it), so a lookup costs one key-index probe and a step per
// capacity whose boundary the key crosses, not a lookup per cache: a miss curve of eleven
// capacities costs about what one cache does. Outcomes and counters are those of a MemoCache
// (lru policy, ways 0) of each capacity, lookup for lookup.
#pragma once

#include <cstdint>
#include <vector>

#include "models/cache/key_index.hpp"
#include "models/cache/memo_cache.hpp"
#include "models/cache/quad_key.hpp"

namespace blursim::cache {

class LruStack {
 public:
  static constexpr std::uint32_t none = 0xFFFFFFFFu;

  // `capacities`: ascending, distinct, each 1 .. MemoCacheConfig::max_capacity (InternalError
  // otherwise: callers build them from validated configurations).
  explicit LruStack(std::vector<std::uint32_t> capacities);

  struct Access {
    // The index of the smallest capacity that held the key before this lookup (a hit there and
    // in every larger one, a miss in every smaller one); capacities().size() when none did.
    std::uint32_t level;
    // Where the key is from now on, < the largest capacity: the same slot at every lookup of
    // the key until it leaves the largest cache. A cache's data for the key can live there,
    // since a hit in any capacity means the key has stayed in the stack since that cache last
    // missed it.
    std::uint32_t slot;
  };
  Access access(const QuadKey& key);

  // Whether a lookup with `access` hit in the cache of capacities()[level].
  static bool hit(const Access& access, std::uint32_t level) { return access.level <= level; }

  // The counters of a MemoCache of capacities()[level] that saw the same lookups.
  MemoCacheCounters counters(std::uint32_t level) const;
  const std::vector<std::uint32_t>& capacities() const { return capacities_; }
  std::uint32_t slots() const { return capacities_.back(); }

 private:
  void unlink(std::uint32_t slot);
  void push_front(std::uint32_t slot);
  // The entries at depth C − 1 of every capacity C smaller than `limit` (the depth the looked-up
  // key comes from; the stack's size for a new key) leave that cache: each boundary moves one
  // up, to `front` (the looked-up key's slot) when the capacity is 1.
  void shift_boundaries(std::uint32_t levels, std::uint32_t front);

  std::vector<std::uint32_t> capacities_;
  std::vector<QuadKey> keys_;            // per slot
  std::vector<std::uint32_t> prev_;      // per slot: towards the most recent, or none
  std::vector<std::uint32_t> next_;      // per slot: towards the least recent, or none
  std::vector<std::uint32_t> level_;     // per slot: the smallest capacity holding it
  std::vector<std::uint32_t> boundary_;  // per capacity: the slot at depth C − 1, or none
  std::uint32_t head_ = none, tail_ = none;
  std::uint32_t size_ = 0;  // keys in the stack, <= the largest capacity
  KeyIndex index_;
  std::uint64_t lookups_ = 0;
  std::vector<std::uint64_t> at_level_;  // per level (and none): lookups whose key was there
};

}  // namespace blursim::cache
