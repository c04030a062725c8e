// The one interface behind every replacement policy of the memoization cache (MODEL.md §6).
//
// The cache owns the tags; a policy only orders the ways of each set and names a victim. The
// cache fills empty ways first, lowest way first, and asks the policy for a victim only when the
// set is full. Each policy lives in its own file (<name>_policy.cpp); adding one means that file,
// one enumerator below and one case in replacement_policy.cpp. (Self-registration from a static
// library would be dropped by the linker, as nothing references the object file.)
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>

namespace blursim {

enum class ReplacementPolicyKind : std::uint8_t { lru, fifo, random, tree_plru };

// "lru", "fifo", "random", "tree_plru".
std::string_view to_string(ReplacementPolicyKind kind);
// The inverse of to_string; throws std::invalid_argument naming the accepted values.
ReplacementPolicyKind parse_replacement_policy(std::string_view name);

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

std::unique_ptr<ReplacementPolicy> make_replacement_policy(ReplacementPolicyKind kind,
                                                           const PolicyGeometry& geometry);

// One factory per policy file.
std::unique_ptr<ReplacementPolicy> make_lru_policy(const PolicyGeometry& geometry);
std::unique_ptr<ReplacementPolicy> make_fifo_policy(const PolicyGeometry& geometry);
std::unique_ptr<ReplacementPolicy> make_random_policy(const PolicyGeometry& geometry);
std::unique_ptr<ReplacementPolicy> make_tree_plru_policy(const PolicyGeometry& geometry);

}  // namespace blursim
