// `blursim run --variants FILE`: more runs of the same config that differ only in their
// memoization caches and shading, shaded alongside the main run from its one rasterization
// (config/shared_raster.hpp says which runs may share it).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace blursim::cli {

struct VariantSpec {
  std::filesystem::path out;      // its output folder
  std::vector<std::string> sets;  // its --set overrides of the run's CONFIG (all of them)
};

// Reads FILE: a JSON list of {"out": "DIR", "set": ["key=value", ...]}. Throws UsageError naming
// the file, the entry and the fix for anything else.
std::vector<VariantSpec> read_variant_specs(const std::filesystem::path& file);

}  // namespace blursim::cli
