// Tree pseudo-LRU: one bit per inner node of a binary tree over the ways; bit 0 sends the victim
// search left, bit 1 right. An access (hit or allocation) sets the bits on its path to point away
// from it.
//
// Explicit ways must be a power of two, as in hardware. A fully associative cache whose capacity
// is not one gets a tree padded to the next power of two; the search never enters a subtree of
// padding leaves alone (the cache still uses every real way).
#include <bit>
#include <memory>
#include <string>
#include <vector>

#include "models/cache/replacement_policy.hpp"
#include "models/common/errors.hpp"

namespace blursim {
namespace {

class TreePlruPolicy final : public ReplacementPolicy {
 public:
  explicit TreePlruPolicy(const PolicyGeometry& g)
      : ways_(g.ways), leaves_(std::bit_ceil(g.ways)), bits_(std::size_t{g.sets} * leaves_, 0) {}

  void on_insert(std::uint32_t set, std::uint32_t way) override { touch(set, way); }
  void on_hit(std::uint32_t set, std::uint32_t way) override { touch(set, way); }
  void on_evict(std::uint32_t, std::uint32_t) override {}

  std::uint32_t victim(std::uint32_t set) override {
    // `first` is the lowest leaf under `node`. The left child always holds a real way (its parent
    // does, and the padding leaves are the highest); the right one may be padding only.
    std::uint32_t node = 1, first = 0;
    for (std::uint32_t half = leaves_ / 2; half > 0; half /= 2) {
      const bool right = bit(set, node) && first + half < ways_;
      node = 2 * node + (right ? 1u : 0u);
      if (right) first += half;
    }
    return first;
  }

 private:
  // Bits of set s live at s * leaves + node, node in [1, leaves); a byte each, as unpacked bytes
  // make the 20-level walks of a 2^20-way tree cheaper than bit masking (1 byte per way).
  bool bit(std::uint32_t set, std::uint32_t node) const {
    return bits_[std::size_t{set} * leaves_ + node] != 0;
  }
  void touch(std::uint32_t set, std::uint32_t way) {
    // Walk up from the leaf: a left child (even) makes its parent point right, and vice versa.
    std::uint8_t* bits = bits_.data() + std::size_t{set} * leaves_;
    for (std::uint32_t node = leaves_ + way; node > 1; node >>= 1) {
      bits[node >> 1] = static_cast<std::uint8_t>((node & 1u) ^ 1u);
    }
  }

  std::uint32_t ways_;
  std::uint32_t leaves_;  // the smallest power of two >= ways
  std::vector<std::uint8_t> bits_;
};

std::unique_ptr<ReplacementPolicy> make(const PolicyGeometry& geometry) {
  if (!geometry.fully_associative && !std::has_single_bit(geometry.ways)) {
    throw UsageError("plru (tree pseudo-LRU) needs a power-of-two number of ways, not " +
                     std::to_string(geometry.ways));
  }
  return std::make_unique<TreePlruPolicy>(geometry);
}

BLURSIM_REGISTER(ReplacementPolicyRegistry, "plru", 3, &make);

}  // namespace
}  // namespace blursim
