#include "sim/config/cache_variant.hpp"

#include <sstream>

#include "models/shading/shading_grid_registry.hpp"

namespace blursim::config {

std::string cache_variant_mismatch(const RunConfig& main, const RunConfig& variant) {
  if (main.shading.mode == shading::kSupersampleMode)
    return "shading.mode is supersample, which has no memoization cache to vary";
  if (main.timing.mode == TimingMode::cycle)
    return "timing.mode is cycle, whose timed model depends on the cache: run each on its own";
  RunConfig same_cache = variant;
  same_cache.cache.capacity_quads = main.cache.capacity_quads;
  same_cache.cache.ways = main.cache.ways;
  same_cache.cache.policy = main.cache.policy;
  same_cache.cache.across_frames = main.cache.across_frames;
  std::istringstream a(resolved_yaml(main));
  std::istringstream b(resolved_yaml(same_cache));
  std::string path;  // the enclosing group of the line, for the message
  for (std::string la, lb; std::getline(a, la);) {
    if (!std::getline(b, lb)) lb.clear();
    if (la != lb) {
      std::string why =
          "it differs in more than cache.capacity_quads, cache.ways, cache.policy and "
          "cache.across_frames: ";
      if (!path.empty()) why += path + ":";
      why += " '";
      why += la;
      why += "' against '";
      why += lb;
      why += "'";
      return why;
    }
    if (!la.empty() && la[0] != ' ') path = la.substr(0, la.find(':'));
  }
  return {};
}

}  // namespace blursim::config
