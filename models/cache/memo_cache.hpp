// The memoization cache of shaded quads (MODEL.md §6): capacity C quads in C/W sets of W ways,
// set = quad_key_hash(key) mod sets, one replacement policy per cache, full-key tags.
//
// lookup() on a miss allocates the key as pending (shading in flight) in an empty way, or in the
// way of a valid victim chosen by the policy; pending entries are never evicted, so a set whose
// ways are all pending returns Outcome::stall and changes nothing but the stall counter (the
// timed mapper retries later). fill() turns a pending entry valid. In functional mode a miss is
// allocated valid at once (the functional driver shades each quad immediately), so no stalls.
//
// Every operation is O(1) in the capacity (hashed key index, intrusive lists or count trees in
// the policies); LRU and FIFO additionally skip pending ways older than the victim.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "models/cache/entry_state.hpp"
#include "models/cache/key_index.hpp"
#include "models/cache/quad_key.hpp"
#include "models/cache/replacement_policy.hpp"

namespace blursim {

enum class Outcome : std::uint8_t {
  hit,          // valid entry: the colours are there
  hit_pending,  // the quad is already being shaded: wait for it, shade nothing new
  miss,         // allocated pending: send the quad to the shaders, then fill()
  stall,        // the set is full of pending entries: nothing changed, retry later
};

struct MemoCacheConfig {
  static constexpr std::uint32_t max_capacity = 1u << 20;

  std::uint32_t capacity = 1024;  // quads, 1 .. max_capacity
  std::uint32_t ways = 0;         // 0 = fully associative; else divides capacity
  ReplacementPolicyKind policy = ReplacementPolicyKind::lru;
  std::uint64_t seed = 0;   // random policy only
  bool functional = false;  // a miss is filled at once
};

// Plain counters (MODEL.md §8 `cache.*`); the simulator registers them. A stall is not a lookup:
// the mapper repeats it, so lookups = hits + hits_pending + misses always.
struct MemoCacheCounters {
  std::uint64_t lookups = 0;
  std::uint64_t hits = 0;
  std::uint64_t hits_pending = 0;
  std::uint64_t misses = 0;
  std::uint64_t evictions = 0;
  std::uint64_t stalls = 0;
  std::uint64_t fills = 0;  // pending entries made valid by fill()

  MemoCacheCounters& operator+=(const MemoCacheCounters& other);
  friend bool operator==(const MemoCacheCounters&, const MemoCacheCounters&) = default;
};

class MemoCache {
 public:
  // Throws std::invalid_argument when the geometry is impossible (the message says why and how).
  explicit MemoCache(const MemoCacheConfig& config);

  Outcome lookup(const QuadKey& key);
  // The pending entry of `key` becomes valid; throws std::logic_error if `key` is not pending.
  void fill(const QuadKey& key);

  // Inspection, without touching replacement state.
  EntryState state(const QuadKey& key) const;  // empty when absent
  std::uint32_t set_of(const QuadKey& key) const { return set_of_hash(quad_key_hash(key)); }
  std::uint32_t pending() const { return pending_; }
  std::uint32_t occupied() const { return occupied_; }

  // Empties every entry (pending ones too) and restarts the policy; counters are kept. O(C).
  void clear();
  void reset_counters() { counters_ = {}; }

  const MemoCacheCounters& counters() const { return counters_; }
  const MemoCacheConfig& config() const { return config_; }
  std::uint32_t sets() const { return sets_; }
  std::uint32_t ways() const { return ways_; }  // per set: the capacity when fully associative

 private:
  std::uint32_t set_of_hash(std::uint64_t hash) const {
    // A mask when sets is a power of two (the usual geometry), the same value as the modulo.
    return static_cast<std::uint32_t>(pow2_sets_ ? hash & (sets_ - 1) : hash % sets_);
  }

  MemoCacheConfig config_;
  std::uint32_t sets_;
  std::uint32_t ways_;
  bool pow2_sets_;

  std::vector<QuadKey> keys_;           // per entry (set * ways + way)
  std::vector<EntryState> states_;      // per entry
  std::vector<std::uint32_t> used_;     // per set: ways [0, used) have been allocated
  std::vector<std::uint32_t> pending_in_set_;
  KeyIndex index_;
  std::unique_ptr<ReplacementPolicy> policy_;
  std::uint32_t pending_ = 0;
  std::uint32_t occupied_ = 0;
  MemoCacheCounters counters_;
};

}  // namespace blursim
