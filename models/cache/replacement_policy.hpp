// The one interface behind every replacement policy of the memoization cache (MODEL.md §6).
//
// The cache owns the tags; a policy only orders the ways of each set and names a victim. The
// cache fills empty ways first, lowest way first, and asks the policy for a victim only when the
// set is full. Each policy lives in its own file (<name>_policy.cpp) and registers its factory in
// ReplacementPolicyRegistry under the name configs give it (cache.policy), so adding one is that
// file alone.
#pragma once

#include <cstdint>
#include <memory>

#include "models/common/registry.hpp"

namespace blursim::cache {

struct PolicyGeometry {
  std::uint32_t sets = 1;
  std::uint32_t ways = 1;  // ways per set (the capacity when fully associative)
  std::uint64_t seed = 0;  // only the random policy draws numbers
};

class ReplacementPolicy {
 public:
  virtual ~ReplacementPolicy() = default;

  // A miss placed a key in `way` (empty before, or the victim just evicted).
  virtual void on_insert(std::uint32_t set, std::uint32_t way) = 0;
  // A lookup found the key in `way`.
  virtual void on_hit(std::uint32_t set, std::uint32_t way) = 0;
  // The entry in `way` is being replaced; on_insert for the same way follows.
  virtual void on_evict(std::uint32_t set, std::uint32_t way) = 0;
  // The way to evict from a full set, below the set's way count.
  virtual std::uint32_t victim(std::uint32_t set) = 0;
};

// A factory may throw UsageError for a geometry the policy cannot serve.
using ReplacementPolicyFactory = std::unique_ptr<ReplacementPolicy> (*)(const PolicyGeometry&);
using ReplacementPolicyRegistry = Registry<ReplacementPolicyFactory>;

}  // namespace blursim::cache
