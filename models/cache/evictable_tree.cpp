#include "models/cache/evictable_tree.hpp"

#include <bit>

namespace blursim {

EvictableTree::EvictableTree(std::uint32_t sets, std::uint32_t ways)
    : leaves_(std::bit_ceil(ways)), counts_(std::size_t{sets} * 2 * leaves_, 0) {}

void EvictableTree::set_evictable(std::uint32_t set, std::uint32_t way, bool evictable) {
  const std::size_t b = base(set);
  std::uint32_t node = leaves_ + way;
  const std::uint32_t value = evictable ? 1u : 0u;
  if (counts_[b + node] == value) return;
  for (; node >= 1; node >>= 1) {
    counts_[b + node] = evictable ? counts_[b + node] + 1 : counts_[b + node] - 1;
  }
}

std::uint32_t EvictableTree::kth(std::uint32_t set, std::uint32_t k) const {
  const std::size_t b = base(set);
  std::uint32_t node = 1;
  while (node < leaves_) {
    const std::uint32_t left = 2 * node;
    if (k < counts_[b + left]) {
      node = left;
    } else {
      k -= counts_[b + left];
      node = left + 1;
    }
  }
  return node - leaves_;
}

}  // namespace blursim
