// First in, first out: hits do not reorder; the victim is the oldest-allocated way.
#include <memory>

#include "models/cache/replacement_policy.hpp"
#include "models/cache/way_list.hpp"

namespace blursim::cache {
namespace {

class FifoPolicy final : public ReplacementPolicy {
 public:
  explicit FifoPolicy(const PolicyGeometry& g) : order_(g.sets, g.ways) {}

  void on_insert(std::uint32_t set, std::uint32_t way) override { order_.push_front(set, way); }
  void on_hit(std::uint32_t, std::uint32_t) override {}
  void on_evict(std::uint32_t set, std::uint32_t way) override { order_.unlink(set, way); }
  std::uint32_t victim(std::uint32_t set) override { return order_.back(set); }

 private:
  WayList order_;  // front = newest allocation
};

std::unique_ptr<ReplacementPolicy> make(const PolicyGeometry& geometry) {
  return std::make_unique<FifoPolicy>(geometry);
}

BLURSIM_REGISTER(ReplacementPolicyRegistry, "fifo", 1, &make);

}  // namespace
}  // namespace blursim::cache
