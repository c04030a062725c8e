// Tree pseudo-LRU: one bit per inner node of a binary tree over the ways; bit 0 sends the victim
// search left, bit 1 right. An access (hit or allocation) sets the bits on its path to point away
// from it. With pending entries the search takes the other child where the pointed subtree holds
// no valid way, so it never stops on a pending way.
//
// The cache accepts explicit ways only as powers of two. A fully associative cache whose capacity
// is not one gets a tree padded to the next power of two; the phantom leaves are never valid, so
// the search always steers around them (the cache still uses every real way).
#include <memory>
#include <vector>

#include "models/cache/evictable_tree.hpp"
#include "models/cache/replacement_policy.hpp"

namespace blursim {
namespace {

class TreePlruPolicy final : public ReplacementPolicy {
 public:
  explicit TreePlruPolicy(const PolicyGeometry& g)
      : valid_(g.sets, g.ways), bits_(std::size_t{g.sets} * valid_.leaves(), 0) {}

  void on_insert(std::uint32_t set, std::uint32_t way, EntryState state) override {
    valid_.set_evictable(set, way, state == EntryState::valid);
    touch(set, way);
  }
  void on_hit(std::uint32_t set, std::uint32_t way) override { touch(set, way); }
  void on_fill(std::uint32_t set, std::uint32_t way) override {
    valid_.set_evictable(set, way, true);
  }
  void on_evict(std::uint32_t set, std::uint32_t way) override {
    valid_.set_evictable(set, way, false);
  }

  std::uint32_t victim(std::uint32_t set, std::span<const EntryState>) override {
    std::uint32_t node = 1;
    while (node < valid_.leaves()) {
      std::uint32_t child = 2 * node + (bit(set, node) ? 1u : 0u);
      if (valid_.count(set, child) == 0) child ^= 1u;
      node = child;
    }
    return node - valid_.leaves();
  }

 private:
  // Bits of set s live at s * leaves + node, node in [1, leaves); a byte each, as unpacked bytes
  // make the 20-level walks of a 2^20-way tree cheaper than bit masking (1 byte per way).
  bool bit(std::uint32_t set, std::uint32_t node) const {
    return bits_[std::size_t{set} * valid_.leaves() + node] != 0;
  }
  void touch(std::uint32_t set, std::uint32_t way) {
    // Walk up from the leaf: a left child (even) makes its parent point right, and vice versa.
    std::uint8_t* bits = bits_.data() + std::size_t{set} * valid_.leaves();
    for (std::uint32_t node = valid_.leaves() + way; node > 1; node >>= 1) {
      bits[node >> 1] = static_cast<std::uint8_t>((node & 1u) ^ 1u);
    }
  }

  EvictableTree valid_;
  std::vector<std::uint8_t> bits_;
};

}  // namespace

std::unique_ptr<ReplacementPolicy> make_tree_plru_policy(const PolicyGeometry& geometry) {
  return std::make_unique<TreePlruPolicy>(geometry);
}

}  // namespace blursim
