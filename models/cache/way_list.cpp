#include "models/cache/way_list.hpp"

namespace blursim::cache {

WayList::WayList(std::uint32_t sets, std::uint32_t ways)
    : ways_(ways),
      head_(sets, none),
      tail_(sets, none),
      prev_(std::size_t{sets} * ways, none),
      next_(std::size_t{sets} * ways, none) {}

void WayList::push_front(std::uint32_t set, std::uint32_t way) {
  const std::size_t e = entry(set, way);
  prev_[e] = none;
  next_[e] = head_[set];
  if (head_[set] != none) {
    prev_[entry(set, head_[set])] = way;
  } else {
    tail_[set] = way;
  }
  head_[set] = way;
}

void WayList::unlink(std::uint32_t set, std::uint32_t way) {
  const std::size_t e = entry(set, way);
  if (prev_[e] != none) {
    next_[entry(set, prev_[e])] = next_[e];
  } else {
    head_[set] = next_[e];
  }
  if (next_[e] != none) {
    prev_[entry(set, next_[e])] = prev_[e];
  } else {
    tail_[set] = prev_[e];
  }
  prev_[e] = next_[e] = none;
}

}  // namespace blursim::cache
