// Least recently used: every lookup that finds or allocates a way makes it the most recent; the
// victim is the least recent way.
#include <memory>

#include "models/cache/replacement_policy.hpp"
#include "models/cache/way_list.hpp"

namespace blursim::cache {
namespace {

class LruPolicy final : public ReplacementPolicy {
 public:
  explicit LruPolicy(const PolicyGeometry& g) : order_(g.sets, g.ways) {}

  void on_insert(std::uint32_t set, std::uint32_t way) override { order_.push_front(set, way); }
  void on_hit(std::uint32_t set, std::uint32_t way) override { order_.move_to_front(set, way); }
  void on_evict(std::uint32_t set, std::uint32_t way) override { order_.unlink(set, way); }
  std::uint32_t victim(std::uint32_t set) override { return order_.back(set); }

 private:
  WayList order_;  // front = most recently used
};

std::unique_ptr<ReplacementPolicy> make(const PolicyGeometry& geometry) {
  return std::make_unique<LruPolicy>(geometry);
}

BLURSIM_REGISTER(ReplacementPolicyRegistry, "lru", 0, &make);

}  // namespace
}  // namespace blursim::cache
