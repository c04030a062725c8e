// The memoization cache of shaded quads (MODEL.md §6): capacity C quads in C/W sets of W ways,
// set = quad_key_hash(key) mod sets, one replacement policy per cache, full-key tags.
//
// lookup() either hits, or misses and allocates the key valid at once (the functional driver
// shades each missed quad immediately) in an empty way, or in the way of a victim chosen by the
// policy. Quads whose shading is still in flight are a matter of timing, not of the cache's
// contents: the timed pipeline's mapper keeps them (sim/pipeline/timed/mapper.hpp).
//
// Every operation is O(1) in the capacity (hashed key index; intrusive lists or per-set bits in
// the policies).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "models/cache/key_index.hpp"
#include "models/cache/quad_key.hpp"
#include "models/cache/replacement_policy.hpp"
#include "models/common/errors.hpp"

namespace blursim::cache {

enum class Outcome : std::uint8_t {
  hit,   // the colours are there
  miss,  // allocated: the quad is shaded
};

struct MemoCacheConfig {
  static constexpr std::uint32_t max_capacity = 1u << 20;

  std::uint32_t capacity = 1024;  // quads, 1 .. max_capacity
  std::uint32_t ways = 0;         // 0 = fully associative; else divides capacity
  std::string policy = "lru";     // a name in ReplacementPolicyRegistry
  std::uint64_t seed = 0;         // random policy only
};

// A configuration mistake, with the setting it is about so that a config check can name its key.
enum class MemoCacheSetting : std::uint8_t { capacity, ways, policy };

class MemoCacheConfigError : public UsageError {
 public:
  MemoCacheConfigError(MemoCacheSetting setting, const std::string& message)
      : UsageError(message), setting_(setting) {}
  MemoCacheSetting setting() const { return setting_; }

 private:
  MemoCacheSetting setting_;
};

// The one check of a cache configuration: throws MemoCacheConfigError when the geometry is
// impossible, no policy has the configured name, or the policy cannot serve the geometry (plru:
// ways not a power of two, the capacity when fully associative); the message says why and how.
// It builds the policy to ask it, O(capacity).
void validate(const MemoCacheConfig& config);

// Plain counters (MODEL.md §8 `cache.*`); the simulator registers them. lookups = hits + misses.
struct MemoCacheCounters {
  std::uint64_t lookups = 0;
  std::uint64_t hits = 0;
  std::uint64_t misses = 0;
  std::uint64_t evictions = 0;

  MemoCacheCounters& operator+=(const MemoCacheCounters& other);
  friend bool operator==(const MemoCacheCounters&, const MemoCacheCounters&) = default;
};

class MemoCache {
 public:
  // Throws MemoCacheConfigError as validate() does.
  explicit MemoCache(const MemoCacheConfig& config);

  // The outcome, and the entry (set · ways + way, below the capacity) that holds the key after
  // the lookup: the slot of the cache's data array where the quad's colours are, until the
  // entry is evicted.
  struct Access {
    Outcome outcome;
    std::uint32_t entry;
  };
  Access access(const QuadKey& key);
  Outcome lookup(const QuadKey& key) { return access(key).outcome; }

  // Inspection, without touching replacement state.
  bool contains(const QuadKey& key) const;
  std::uint32_t set_of(const QuadKey& key) const { return set_of_hash(quad_key_hash(key)); }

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

  std::vector<QuadKey> keys_;        // per entry (set * ways + way)
  std::vector<std::uint32_t> used_;  // per set: ways [0, used) hold a key, the rest are empty
  KeyIndex index_;
  std::unique_ptr<ReplacementPolicy> policy_;
  MemoCacheCounters counters_;
  // The entry the last lookup found or allocated (none before the first) and its set.
  std::uint32_t last_entry_ = KeyIndex::none;
  std::uint32_t last_set_ = 0;
};

}  // namespace blursim::cache
