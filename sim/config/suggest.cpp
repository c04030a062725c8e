#include "sim/config/suggest.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace blursim::config {
namespace {
std::string_view last_component(std::string_view path) {
  auto dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}
}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_key(std::string_view unknown,
                                       const std::vector<std::string>& known) {
  for (const auto& k : known)
    if (last_component(k) == last_component(unknown)) return k;
  const std::string_view leaf = last_component(unknown);
  const std::size_t limit = std::max<std::size_t>(2, leaf.size() / 3);
  // A distance is at least the difference of the lengths, so a comparison that could not come
  // within `limit` is skipped: the answer is the same, and a long unknown key (the fuzzers' 64 KB
  // ones) costs its length, not its length times every key's.
  const auto within = [&](std::string_view a, std::string_view b) {
    return (a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) <= limit;
  };
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& k : known) {
    // Compare whole paths, and the last components alone (a typo in the leaf name).
    std::optional<std::size_t> d;
    if (within(unknown, k)) d = edit_distance(unknown, k);
    if (within(leaf, last_component(k)))
      d = std::min(d.value_or(SIZE_MAX), edit_distance(leaf, last_component(k)));
    if (d && (!best || *d < best_distance)) {
      best = k;
      best_distance = *d;
    }
  }
  if (best && best_distance <= limit) return best;
  return std::nullopt;
}

}  // namespace blursim::config
