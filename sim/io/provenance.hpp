// What produced a result: written into every stats.json so a number can be traced to its build,
// config and machine (gem5's "the definitive version of what was simulated").
#pragma once

#include <cstdint>
#include <string>

namespace blursim::io {

struct Provenance {
  std::string blursim_version;
  std::string git_revision;
  std::string config_hash;
  std::uint64_t seed = 0;
  std::string host;
  std::string isa;          // the vectorised paths that ran (models/common/isa.hpp)
  std::string started_utc;  // ISO 8601
  double wall_seconds = 0.0;
  std::uint64_t peak_rss_bytes = 0;
};

// Fields that differ between two runs of the same config and seed (excluded from determinism
// comparisons).
inline constexpr const char* kVolatileProvenanceFields[] = {"host", "isa", "started_utc",
                                                            "wall_seconds", "peak_rss_bytes"};

// Version and revision of this build, host name and start time of now; the rest left to the caller.
Provenance current_provenance(std::string config_hash, std::uint64_t seed);

// The peak resident set size of this process so far.
std::uint64_t peak_rss_bytes();

}  // namespace blursim::io
