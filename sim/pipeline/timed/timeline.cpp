#include "sim/pipeline/timed/timeline.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "sim/io/stats_writer.hpp"

namespace blursim::pipeline::timed {

std::uint32_t Timeline::add_track(std::string name) {
  tracks_.push_back(Track{std::move(name)});
  return static_cast<std::uint32_t>(tracks_.size() - 1);
}

std::uint32_t Timeline::add_counter(std::string name, std::string field) {
  counters_.push_back(Counter{std::move(name), std::move(field)});
  return static_cast<std::uint32_t>(counters_.size() - 1);
}

void Timeline::push(const Event& e) {
  if (events_.size() >= kMaxEvents) {
    truncated_ = true;
    return;
  }
  events_.push_back(e);
}

void Timeline::close(std::uint32_t track) {
  Track& t = tracks_[track];
  if (t.to > t.from) push(Event{false, track, t.from, t.to - t.from, 0.0});
  t.from = t.to = 0;
}

void Timeline::busy(std::uint32_t track, std::uint64_t from, std::uint64_t to) {
  from = std::max(from, start_);
  to = std::min(to, end_);
  if (to <= from) return;
  Track& t = tracks_[track];
  if (t.to > t.from && from <= t.to) {
    t.to = std::max(t.to, to);
    return;
  }
  close(track);
  tracks_[track].from = from;
  tracks_[track].to = to;
}

void Timeline::counter(std::uint32_t id, std::uint64_t at, double value) {
  if (at < start_ || at >= end_) return;
  Counter& c = counters_[id];
  if (c.any && c.last == value) return;
  c.any = true;
  c.last = value;
  push(Event{true, id, at, 0, value});
}

void Timeline::write(const std::filesystem::path& file) {
  for (std::uint32_t t = 0; t < tracks_.size(); ++t) close(t);
  // Trace-event timestamps are in microseconds: cycle / MHz.
  auto us = [this](std::uint64_t cycle) { return static_cast<double>(cycle) / mhz_; };
  std::ostringstream out;
  out.precision(10);
  out << "{\"displayTimeUnit\":\"ns\",\"otherData\":{\"clock_mhz\":" << mhz_
      << ",\"window_start_cycle\":" << start_ << ",\"window_end_cycle\":" << end_
      << ",\"max_events\":" << kMaxEvents << ",\"truncated\":" << (truncated_ ? "true" : "false")
      << "},\"traceEvents\":[\n";
  out << "{\"ph\":\"M\",\"name\":\"process_name\",\"pid\":1,\"tid\":0,\"args\":{\"name\":\"blursim "
         "timed pipeline\"}}";
  for (std::uint32_t t = 0; t < tracks_.size(); ++t) {
    out << ",\n{\"ph\":\"M\",\"name\":\"thread_name\",\"pid\":1,\"tid\":" << t + 1
        << ",\"args\":{\"name\":\"" << tracks_[t].name << "\"}}";
    out << ",\n{\"ph\":\"M\",\"name\":\"thread_sort_index\",\"pid\":1,\"tid\":" << t + 1
        << ",\"args\":{\"sort_index\":" << t + 1 << "}}";
  }
  for (const Event& e : events_) {
    if (e.is_counter) {
      const Counter& c = counters_[e.id];
      out << ",\n{\"ph\":\"C\",\"name\":\"" << c.name << "\",\"pid\":1,\"ts\":" << us(e.at)
          << ",\"args\":{\"" << c.field << "\":" << e.value << "}}";
    } else {
      out << ",\n{\"ph\":\"X\",\"name\":\"busy\",\"cat\":\"unit\",\"pid\":1,\"tid\":" << e.id + 1
          << ",\"ts\":" << us(e.at) << ",\"dur\":" << us(e.dur) << ",\"args\":{\"cycle\":" << e.at
          << ",\"cycles\":" << e.dur << "}}";
    }
  }
  out << "\n]}\n";
  io::write_file_atomically(file, out.str());
}

}  // namespace blursim::pipeline::timed
