// Replacement policies register themselves by name: a policy defined here, in a file no list
// mentions, is found by name and used by the cache.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "models/cache/memo_cache.hpp"
#include "models/cache/replacement_policy.hpp"

namespace blursim {
namespace {

// Most recently used: the victim is the way looked up last.
class MruPolicy final : public cache::ReplacementPolicy {
 public:
  explicit MruPolicy(const cache::PolicyGeometry& g) : last_(g.sets, 0) {}
  void on_insert(std::uint32_t set, std::uint32_t way) override { last_[set] = way; }
  void on_hit(std::uint32_t set, std::uint32_t way) override { last_[set] = way; }
  void on_evict(std::uint32_t, std::uint32_t) override {}
  std::uint32_t victim(std::uint32_t set) override { return last_[set]; }

 private:
  std::vector<std::uint32_t> last_;  // per set
};

std::unique_ptr<cache::ReplacementPolicy> make_mru(const cache::PolicyGeometry& g) {
  return std::make_unique<MruPolicy>(g);
}
BLURSIM_REGISTER(cache::ReplacementPolicyRegistry, "mru", 100, &make_mru);

TEST(ReplacementRegistry, BuiltInPoliciesInTheirOrderThenOthers) {
  const std::vector<std::string> want = {"lru", "fifo", "random", "plru", "mru"};
  EXPECT_EQ(cache::ReplacementPolicyRegistry::names(), want);
}

TEST(ReplacementRegistryDeathTest, ANameRegisteredTwiceAborts) {
  EXPECT_DEATH(cache::ReplacementPolicyRegistry::add("lru", 0, &make_mru),
               "\"lru\" is registered twice");
}

TEST(ReplacementRegistry, APolicyRegisteredElsewhereIsFoundByName) {
  ASSERT_NE(cache::ReplacementPolicyRegistry::find("mru"), nullptr);
  cache::MemoCacheConfig c;
  c.capacity = 2;
  c.policy = "mru";
  cache::MemoCache cache(c);
  const cache::QuadKey a{0, 0, 0, 0}, b{0, 0, 1, 0}, d{0, 0, 2, 0};
  cache.lookup(a);
  cache.lookup(b);
  EXPECT_EQ(cache.lookup(b), cache::Outcome::hit);  // b, the newer, is looked up last
  EXPECT_EQ(cache.lookup(d), cache::Outcome::miss);
  // LRU and FIFO would both evict a.
  EXPECT_FALSE(cache.contains(b));
  EXPECT_TRUE(cache.contains(a));
}

}  // namespace
}  // namespace blursim
