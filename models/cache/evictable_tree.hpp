// Per set, a complete binary tree over the ways (padded to a power of two) whose nodes count the
// valid, hence evictable, ways below them. It lets the random policy draw the k-th valid way and
// tree-PLRU steer around pending subtrees in O(log ways), even when ways = capacity = 2^20.
// Heap layout: node 1 is the root, node n has children 2n and 2n+1, way w is leaf leaves + w.
#pragma once

#include <cstdint>
#include <vector>

namespace blursim {

class EvictableTree {
 public:
  EvictableTree(std::uint32_t sets, std::uint32_t ways);

  std::uint32_t leaves() const { return leaves_; }
  void set_evictable(std::uint32_t set, std::uint32_t way, bool evictable);
  std::uint32_t count(std::uint32_t set, std::uint32_t node) const {
    return counts_[base(set) + node];
  }
  std::uint32_t total(std::uint32_t set) const { return count(set, 1); }
  // The k-th evictable way in way order, 0 <= k < total(set).
  std::uint32_t kth(std::uint32_t set, std::uint32_t k) const;

 private:
  std::size_t base(std::uint32_t set) const { return std::size_t{set} * 2 * leaves_; }

  std::uint32_t leaves_;  // the smallest power of two >= ways; leaves past `ways` stay 0
  std::vector<std::uint32_t> counts_;
};

}  // namespace blursim
