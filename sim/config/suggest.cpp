#include "sim/config/suggest.hpp"

#include <algorithm>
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
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& k : known) {
    // Compare whole paths, and the last components alone (a typo in the leaf name).
    const std::size_t d = std::min(edit_distance(unknown, k),
                                   edit_distance(last_component(unknown), last_component(k)));
    if (!best || d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, last_component(unknown).size() / 3);
  if (best && best_distance <= limit) return best;
  return std::nullopt;
}

}  // namespace blursim::config
