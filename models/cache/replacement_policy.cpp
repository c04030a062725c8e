#include "models/cache/replacement_policy.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace blursim {
namespace {

constexpr std::array<std::pair<ReplacementPolicyKind, std::string_view>, 4> policy_names{{
    {ReplacementPolicyKind::lru, "lru"},
    {ReplacementPolicyKind::fifo, "fifo"},
    {ReplacementPolicyKind::random, "random"},
    {ReplacementPolicyKind::tree_plru, "tree_plru"},
}};

}  // namespace

std::string_view to_string(ReplacementPolicyKind kind) {
  for (const auto& [k, name] : policy_names) {
    if (k == kind) return name;
  }
  throw std::invalid_argument("unknown replacement policy kind " +
                              std::to_string(static_cast<int>(kind)));
}

ReplacementPolicyKind parse_replacement_policy(std::string_view name) {
  std::string accepted;
  for (const auto& [kind, n] : policy_names) {
    if (n == name) return kind;
    accepted += accepted.empty() ? "" : ", ";
    accepted += n;
  }
  throw std::invalid_argument("unknown cache replacement policy '" + std::string(name) +
                              "': use one of " + accepted);
}

std::unique_ptr<ReplacementPolicy> make_replacement_policy(ReplacementPolicyKind kind,
                                                           const PolicyGeometry& geometry) {
  switch (kind) {
    case ReplacementPolicyKind::lru: return make_lru_policy(geometry);
    case ReplacementPolicyKind::fifo: return make_fifo_policy(geometry);
    case ReplacementPolicyKind::random: return make_random_policy(geometry);
    case ReplacementPolicyKind::tree_plru: return make_tree_plru_policy(geometry);
  }
  throw std::invalid_argument("unknown replacement policy kind " +
                              std::to_string(static_cast<int>(kind)));
}

}  // namespace blursim
