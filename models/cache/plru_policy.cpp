// Tree pseudo-LRU: one bit per inner node of a binary tree over the ways; bit 0 sends the victim
// search left, bit 1 right. An access (hit or allocation) sets the bits on its path to point away
// from it.
//
// The ways must be a power of two, as in hardware (the capacity when fully associative).
#include <bit>
#include <memory>
#include <string>
#include <vector>

#include "models/cache/replacement_policy.hpp"
#include "models/common/errors.hpp"

namespace blursim::cache {
namespace {

class TreePlruPolicy final : public ReplacementPolicy {
 public:
  explicit TreePlruPolicy(const PolicyGeometry& g)
      : leaves_(g.ways), bits_(std::size_t{g.sets} * leaves_, 0) {}

  void on_insert(std::uint32_t set, std::uint32_t way) override { touch(set, way); }
  void on_hit(std::uint32_t set, std::uint32_t way) override { touch(set, way); }
  void on_evict(std::uint32_t, std::uint32_t) override {}

  std::uint32_t victim(std::uint32_t set) override {
    std::uint32_t node = 1;
    while (node < leaves_) node = 2 * node + (bit(set, node) ? 1u : 0u);
    return node - leaves_;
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

  std::uint32_t leaves_;  // the ways, a power of two
  std::vector<std::uint8_t> bits_;
};

std::unique_ptr<ReplacementPolicy> make(const PolicyGeometry& geometry) {
  if (!std::has_single_bit(geometry.ways)) {
    throw UsageError("plru (tree pseudo-LRU) needs a power-of-two number of ways, not " +
                     std::to_string(geometry.ways));
  }
  return std::make_unique<TreePlruPolicy>(geometry);
}

BLURSIM_REGISTER(ReplacementPolicyRegistry, "plru", 3, &make);

}  // namespace
}  // namespace blursim::cache
