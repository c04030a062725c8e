// Finds the cache entry holding a QuadKey in O(1) at any associativity, so a fully associative
// cache of 2^20 quads costs what a 16-way one does. Open addressing with linear probing, a table
// at most half full, and backward-shift deletion (no tombstones, so probe lengths do not grow over
// a long run of evictions). A slot holds the entry number and the top 32 bits of the key's hash:
// probes compare those before touching the key, and deletion finds home slots without rehashing,
// which at 2^20 entries saves most of the memory accesses of a lookup.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "models/cache/quad_key.hpp"

namespace blursim::cache {

class KeyIndex {
 public:
  static constexpr std::uint32_t none = 0xFFFFFFFFu;

  // max_entries <= 2^31, so the table (<= 2^32 slots) is addressed by the top 32 bits of a hash
  // (InternalError otherwise: the cache's capacity is far below).
  explicit KeyIndex(std::uint32_t max_entries);

  // The entry whose key equals `key`, or none. `keys` maps entry numbers to their keys.
  std::uint32_t find(const QuadKey& key, std::uint64_t hash, std::span<const QuadKey> keys) const {
    const auto tag = static_cast<std::uint32_t>(hash >> 32);
    for (std::size_t slot = home(tag);; slot = (slot + 1) & mask_) {
      const std::uint64_t s = slots_[slot];
      const auto entry = static_cast<std::uint32_t>(s);
      if (entry == none) return none;
      if (static_cast<std::uint32_t>(s >> 32) == tag && keys[entry] == key) return entry;
    }
  }
  // `entry` (holding a key with this hash) must not be in the index yet.
  void insert(std::uint64_t hash, std::uint32_t entry);
  // Removes `entry`, whose key has this hash.
  void erase(std::uint64_t hash, std::uint32_t entry);

 private:
  static constexpr std::uint64_t empty = ~std::uint64_t{0};

  // The high bits of the hash: the set index is the hash modulo the set count, i.e. its low bits
  // when that is a power of two, so probing stays independent of the set.
  std::size_t home(std::uint32_t tag) const { return static_cast<std::size_t>(tag >> shift_); }

  std::vector<std::uint64_t> slots_;  // tag << 32 | entry, or empty
  std::size_t mask_;
  unsigned shift_;  // 32 - log2(table size)
};

}  // namespace blursim::cache
