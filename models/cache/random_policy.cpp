// Seeded random replacement: the victim is way k of the full set, k = SplitMix64(seed).next() mod
// ways. One number is drawn per eviction and none on a hit or a fill into an empty way, so the
// sequence depends only on the access stream. (The modulo bias, below 2^-40 for sets up to 2^20
// ways, is irrelevant here.)
#include <memory>

#include "models/cache/replacement_policy.hpp"
#include "models/common/split_mix64.hpp"

namespace blursim::cache {
namespace {

class RandomPolicy final : public ReplacementPolicy {
 public:
  explicit RandomPolicy(const PolicyGeometry& g) : ways_(g.ways), rng_(g.seed) {}

  void on_insert(std::uint32_t, std::uint32_t) override {}
  void on_hit(std::uint32_t, std::uint32_t) override {}
  void on_evict(std::uint32_t, std::uint32_t) override {}
  std::uint32_t victim(std::uint32_t) override {
    return static_cast<std::uint32_t>(rng_.next() % ways_);
  }

 private:
  std::uint32_t ways_;
  SplitMix64 rng_;
};

std::unique_ptr<ReplacementPolicy> make(const PolicyGeometry& geometry) {
  return std::make_unique<RandomPolicy>(geometry);
}

BLURSIM_REGISTER(ReplacementPolicyRegistry, "random", 2, &make);

}  // namespace
}  // namespace blursim::cache
