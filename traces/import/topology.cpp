#include "traces/import/topology.hpp"

namespace blursim::traces {

std::vector<std::uint32_t> strip_to_list(const std::vector<std::uint32_t>& strip) {
  std::vector<std::uint32_t> list;
  if (strip.size() < 3) return list;
  list.reserve(3 * (strip.size() - 2));
  for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
    const std::size_t odd = i % 2;
    list.insert(list.end(), {strip[i], strip[i + 1 + odd], strip[i + 2 - odd]});
  }
  return list;
}

std::vector<std::uint32_t> fan_to_list(const std::vector<std::uint32_t>& fan) {
  std::vector<std::uint32_t> list;
  if (fan.size() < 3) return list;
  list.reserve(3 * (fan.size() - 2));
  for (std::size_t i = 0; i + 2 < fan.size(); ++i) {
    list.insert(list.end(), {fan[i + 1], fan[i + 2], fan[0]});
  }
  return list;
}

}  // namespace blursim::traces
