// The counters of a run frame by frame, written as frames.csv (README "Outputs", MODEL.md §8):
// one row per frame of the trace, in order, with each counter's count within that frame, so the
// rows of a column sum to the counter's total in stats.json. Ratios and other values are not
// per frame: they follow from the counts (cache.hits / shading.lookups is the frame's hit rate).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sim/kernel/stats.hpp"

namespace blursim::io {

// Counters a run takes from another's registry: those in `groups` ("frame": frame.*; or a
// counter's own name). A variant's rasterization counts are the main run's, for one.
struct SharedCounters {
  const stats::Registry* from = nullptr;
  std::vector<std::string_view> groups;
};

class FrameCounters {
 public:
  // Every counter of `registry` but those named in `not_sums` (counters that are not a sum over
  // frames), in registration order, and then the `extra` columns (counts the caller keeps
  // outside the registry, such as the cycle model's cycles).
  FrameCounters(const stats::Registry& registry, const std::vector<std::string_view>& not_sums,
                std::vector<std::string> extra);

  // After a frame: each counter's value now less its value after the previous frame. A counter
  // in one of the groups of `shared` is read from that registry instead. `extra` holds the
  // running totals of the extra columns, in their order.
  void end_frame(const stats::Registry& registry, const std::vector<std::uint64_t>& extra = {},
                 const std::vector<SharedCounters>& shared = {});

  std::size_t frames() const { return rows_.size(); }
  // frame,<column>,...: one row per frame; written to a temporary name and renamed.
  void write_csv(const std::filesystem::path& file) const;

 private:
  std::vector<std::string> names_;  // the registry's counters, then the extra columns
  std::size_t counters_ = 0;        // how many of names_ are the registry's
  std::vector<std::uint64_t> last_;
  std::vector<std::vector<std::uint64_t>> rows_;
};

}  // namespace blursim::io
