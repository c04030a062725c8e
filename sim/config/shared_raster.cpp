#include "sim/config/shared_raster.hpp"

#include <sstream>

namespace blursim::config {

std::string shared_raster_mismatch(const RunConfig& main, const RunConfig& variant) {
  if (main.timing.mode == TimingMode::cycle)
    return "timing.mode is cycle, whose timed model depends on the cache: run each on its own";
  RunConfig same = variant;
  same.cache.capacity_quads = main.cache.capacity_quads;
  same.cache.ways = main.cache.ways;
  same.cache.policy = main.cache.policy;
  same.cache.across_frames = main.cache.across_frames;
  same.shading.mode = main.shading.mode;
  same.shading.ds_spacing = main.shading.ds_spacing;
  same.aas = main.aas;
  std::istringstream a(resolved_yaml(main));
  std::istringstream b(resolved_yaml(same));
  std::string path;  // the enclosing group of the line, for the message
  for (std::string la, lb; std::getline(a, la);) {
    if (!std::getline(b, lb)) lb.clear();
    if (la != lb) {
      std::string why =
          "it differs in more than its cache (cache.capacity_quads, cache.ways, cache.policy, "
          "cache.across_frames) and its shading (shading.mode, shading.ds_spacing, aas.*): ";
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

bool same_shading(const RunConfig& a, const RunConfig& b) {
  return a.shading.mode == b.shading.mode && a.shading.ds_spacing == b.shading.ds_spacing &&
         a.aas.epsilon == b.aas.epsilon && a.aas.max_spacing == b.aas.max_spacing &&
         a.aas.direction == b.aas.direction && a.aas.origin == b.aas.origin &&
         a.aas.split_px == b.aas.split_px;
}

std::vector<std::size_t> shading_leaders(std::span<const RunConfig* const> runs) {
  std::vector<std::size_t> leader(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    leader[r] = r;
    for (std::size_t k = 0; k < r; ++k)
      if (leader[k] == k && same_shading(*runs[k], *runs[r])) {
        leader[r] = k;
        break;
      }
  }
  return leader;
}

}  // namespace blursim::config
