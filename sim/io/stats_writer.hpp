// Writes a statistics registry as nested stats.json (with a provenance block) and as a one-row
// flat stats.csv with dotted column names. The format is documented in README.md ("Outputs").
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/io/provenance.hpp"
#include "sim/kernel/stats.hpp"

namespace blursim::io {

// {"provenance": {...}, "stats": {nested by dotted name}}; counters are integers, values are
// numbers, distributions {count, sum, mean, min, max, stddev}, histograms {lo, hi, buckets,
// underflow, overflow, count, mean, min, max}. Non-finite values are written as null.
nlohmann::ordered_json stats_json(const stats::Registry& registry, const Provenance& provenance);

// The flat columns: name -> value, distributions and histograms as name.count, name.mean, ...
// (buckets are in the JSON only). Provenance columns are prefixed "provenance.".
std::vector<std::pair<std::string, std::string>> stats_columns(const stats::Registry& registry,
                                                               const Provenance& provenance);

// Both files are written to a temporary name and renamed, so a reader never sees half a file.
void write_stats_json(const std::filesystem::path& file, const stats::Registry& registry,
                      const Provenance& provenance);
void write_stats_csv(const std::filesystem::path& file, const stats::Registry& registry,
                     const Provenance& provenance);

// Writes `text` to `file` through a temporary file in the same folder and a rename.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace blursim::io
