// Least recently used: every lookup that finds or allocates a way makes it the most recent; the
// victim is the least recent valid way. Pending ways are skipped, so the walk from the back costs
// the number of pending ways older than the victim (none in the functional driver).
#include <memory>

#include "models/cache/replacement_policy.hpp"
#include "models/cache/way_list.hpp"

namespace blursim {
namespace {

class LruPolicy final : public ReplacementPolicy {
 public:
  explicit LruPolicy(const PolicyGeometry& g) : order_(g.sets, g.ways) {}

  void on_insert(std::uint32_t set, std::uint32_t way, EntryState) override {
    order_.push_front(set, way);
  }
  void on_hit(std::uint32_t set, std::uint32_t way) override { order_.move_to_front(set, way); }
  void on_fill(std::uint32_t, std::uint32_t) override {}
  void on_evict(std::uint32_t set, std::uint32_t way) override { order_.unlink(set, way); }

  std::uint32_t victim(std::uint32_t set, std::span<const EntryState> states) override {
    std::uint32_t way = order_.back(set);
    while (way != WayList::none && states[way] != EntryState::valid) way = order_.prev(set, way);
    return way;
  }

 private:
  WayList order_;  // front = most recently used
};

}  // namespace

std::unique_ptr<ReplacementPolicy> make_lru_policy(const PolicyGeometry& geometry) {
  return std::make_unique<LruPolicy>(geometry);
}

}  // namespace blursim
