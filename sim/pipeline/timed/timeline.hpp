// The timed run's timeline in Chrome trace-event format (loads in Perfetto and chrome://tracing):
// a track (tid) per unit with its busy intervals as complete ("X") events, and counter ("C")
// events for FIFO occupancy and each mapper's cache hit rate. Only cycles in [start, end) are
// kept, intervals clipped to the window, and at most kMaxEvents events in all (later ones are
// dropped and the file says "truncated": true), so a long run cannot write an unbounded file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace blursim::pipeline::timed {

class Timeline {
 public:
  static constexpr std::size_t kMaxEvents = 1'000'000;

  Timeline(std::uint64_t start, std::uint64_t end, double clock_mhz)
      : start_(start), end_(end), mhz_(clock_mhz) {}

  // A track for a unit; returns its id.
  std::uint32_t add_track(std::string name);
  // A counter series (a FIFO's occupancy, a cache's hit rate); returns its id.
  std::uint32_t add_counter(std::string name, std::string field);

  // The unit was busy in cycles [from, to); adjacent intervals of a track are merged.
  void busy(std::uint32_t track, std::uint64_t from, std::uint64_t to);
  // The counter's value from cycle `at` on (repeats of the same value are dropped).
  void counter(std::uint32_t id, std::uint64_t at, double value);

  // Ends the open intervals and writes the JSON.
  void write(const std::filesystem::path& file);

  std::size_t events() const { return events_.size(); }
  bool truncated() const { return truncated_; }

 private:
  struct Event {
    bool is_counter;
    std::uint32_t id;
    std::uint64_t at, dur;
    double value;
  };
  struct Track {
    std::string name;
    std::uint64_t from = 0, to = 0;  // the open interval, empty if from == to
  };
  struct Counter {
    std::string name, field;
    double last = -1.0;
    bool any = false;
  };
  void push(const Event& e);
  void close(std::uint32_t track);

  std::uint64_t start_, end_;
  double mhz_;
  std::vector<Track> tracks_;
  std::vector<Counter> counters_;
  std::vector<Event> events_;
  bool truncated_ = false;
};

}  // namespace blursim::pipeline::timed
