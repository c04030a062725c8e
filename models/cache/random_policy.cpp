// Seeded random replacement: the victim is the k-th valid way of the set in way order, with
// k = SplitMix64(seed).next() mod (valid ways). One number is drawn per eviction and none on a
// hit, a fill into an empty way or a stall, so the sequence depends only on the access stream.
// (The modulo bias, below 2^-40 for sets up to 2^20 ways, is irrelevant here.)
#include <memory>

#include "models/cache/evictable_tree.hpp"
#include "models/cache/replacement_policy.hpp"
#include "models/cache/split_mix64.hpp"

namespace blursim {
namespace {

class RandomPolicy final : public ReplacementPolicy {
 public:
  explicit RandomPolicy(const PolicyGeometry& g) : valid_(g.sets, g.ways), rng_(g.seed) {}

  void on_insert(std::uint32_t set, std::uint32_t way, EntryState state) override {
    valid_.set_evictable(set, way, state == EntryState::valid);
  }
  void on_hit(std::uint32_t, std::uint32_t) override {}
  void on_fill(std::uint32_t set, std::uint32_t way) override {
    valid_.set_evictable(set, way, true);
  }
  void on_evict(std::uint32_t set, std::uint32_t way) override {
    valid_.set_evictable(set, way, false);
  }

  std::uint32_t victim(std::uint32_t set, std::span<const EntryState>) override {
    const std::uint64_t k = rng_.next() % valid_.total(set);
    return valid_.kth(set, static_cast<std::uint32_t>(k));
  }

 private:
  EvictableTree valid_;
  SplitMix64 rng_;
};

}  // namespace

std::unique_ptr<ReplacementPolicy> make_random_policy(const PolicyGeometry& geometry) {
  return std::make_unique<RandomPolicy>(geometry);
}

}  // namespace blursim
