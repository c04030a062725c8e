// Per-set intrusive doubly linked lists of ways, preallocated: the recency order of LRU and the
// insertion order of FIFO, with O(1) insert, unlink and move-to-front at any associativity.
#pragma once

#include <cstdint>
#include <vector>

namespace blursim::cache {

class WayList {
 public:
  static constexpr std::uint32_t none = 0xFFFFFFFFu;

  WayList(std::uint32_t sets, std::uint32_t ways);

  void push_front(std::uint32_t set, std::uint32_t way);
  void unlink(std::uint32_t set, std::uint32_t way);
  void move_to_front(std::uint32_t set, std::uint32_t way) {
    if (head_[set] == way) return;
    unlink(set, way);
    push_front(set, way);
  }
  // The way at the back (oldest), or none when the set's list is empty.
  std::uint32_t back(std::uint32_t set) const { return tail_[set]; }

 private:
  std::size_t entry(std::uint32_t set, std::uint32_t way) const {
    return std::size_t{set} * ways_ + way;
  }

  std::uint32_t ways_;
  std::vector<std::uint32_t> head_, tail_;  // per set
  std::vector<std::uint32_t> prev_, next_;  // per entry, as ways within the set
};

}  // namespace blursim::cache
