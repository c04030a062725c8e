#include "sim/io/frame_counters.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "models/common/errors.hpp"
#include "sim/io/stats_writer.hpp"

namespace blursim::io {

namespace {
bool in_group(std::string_view name, std::string_view group) {
  return name == group ||
         (name.size() > group.size() && name.starts_with(group) && name[group.size()] == '.');
}
}  // namespace

FrameCounters::FrameCounters(const stats::Registry& registry,
                             const std::vector<std::string_view>& not_sums,
                             std::vector<std::string> extra) {
  for (const stats::Descriptor& d : registry.descriptors())
    if (d.kind == stats::Kind::counter &&
        std::find(not_sums.begin(), not_sums.end(), d.name) == not_sums.end())
      names_.push_back(d.name);
  counters_ = names_.size();
  for (std::string& e : extra) names_.push_back(std::move(e));
  last_.assign(names_.size(), 0);
}

void FrameCounters::end_frame(const stats::Registry& registry,
                              const std::vector<std::uint64_t>& extra,
                              const std::vector<SharedCounters>& shared) {
  if (extra.size() != names_.size() - counters_)
    throw InternalError("frame counters: " + std::to_string(extra.size()) + " extra values for " +
                        std::to_string(names_.size() - counters_) + " extra columns");
  std::vector<std::uint64_t>& row = rows_.emplace_back(names_.size());
  for (std::size_t i = 0; i < names_.size(); ++i) {
    std::uint64_t now = 0;
    if (i < counters_) {
      const stats::Registry* from = &registry;
      for (const SharedCounters& other : shared)
        for (const std::string_view g : other.groups)
          if (in_group(names_[i], g)) from = other.from;
      now = from->get_counter(names_[i]).value();
    } else {
      now = extra[i - counters_];
    }
    if (now < last_[i])
      throw InternalError("frame counters: " + names_[i] + " went down between frames");
    row[i] = now - last_[i];
    last_[i] = now;
  }
}

void FrameCounters::write_csv(const std::filesystem::path& file) const {
  std::string text = "frame";
  for (const std::string& name : names_) text += "," + name;
  text += "\n";
  for (std::size_t f = 0; f < rows_.size(); ++f) {
    text += std::to_string(f);
    for (const std::uint64_t v : rows_[f]) text += "," + std::to_string(v);
    text += "\n";
  }
  write_file_atomically(file, text);
}

}  // namespace blursim::io
