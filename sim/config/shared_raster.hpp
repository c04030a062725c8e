// Which runs can share one rasterization (run --variants, render_frame's RunVariant): those that
// differ only in their memoization caches and their shading. Neither decides what a sample
// covers or its depth test, so such runs see the same covered samples in the same order; a run
// that shades alike (the same shading settings) also sees the same lookups, and only its caches'
// statistics, heat maps and cache traces differ.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "sim/config/run_config.hpp"

namespace blursim::config {

// The keys a variant may change: its caches' and its shading's.
inline constexpr const char* kCacheVariantKeys[] = {"cache.capacity_quads", "cache.ways",
                                                    "cache.policy", "cache.across_frames"};
inline constexpr const char* kShadingVariantKeys[] = {
    "shading.mode",  "shading.ds_spacing", "aas.epsilon", "aas.max_spacing",
    "aas.direction", "aas.origin",         "aas.split_px"};

// Why `variant` cannot be shaded alongside `main`, or empty: it differs in a key of neither list
// above (the first such line of the resolved configs is named), or the runs have a timed model
// (timing.mode: cycle, whose stalls depend on the cache and the shading: one timed model per
// run).
std::string shared_raster_mismatch(const RunConfig& main, const RunConfig& variant);

// Whether two runs shade alike: the same kShadingVariantKeys.
bool same_shading(const RunConfig& a, const RunConfig& b);

// Per run of `runs` (the main run first, then its variants): the first run that shades alike,
// the leader of its shading group, which shades the group's colours (the others only what their
// caches change).
std::vector<std::size_t> shading_leaders(std::span<const RunConfig* const> runs);

}  // namespace blursim::config
