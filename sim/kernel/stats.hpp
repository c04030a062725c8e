// The statistics registry (MODEL.md §8). Each component registers its statistics once, by dotted
// name with a unit and a description, and keeps a reference to update; sim/io writes the registry
// as nested stats.json and a one-row flat stats.csv. The same declarations drive `blursim info`.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace blursim::stats {

enum class Kind { counter, value, distribution, histogram };
const char* kind_name(Kind kind);

struct Descriptor {
  std::string name;  // dotted path, e.g. "cache.hits"
  Kind kind = Kind::counter;
  std::string unit;  // e.g. "quads", "px", "1" for a ratio
  std::string description;
};

// A 64-bit event count.
class Counter {
 public:
  void add(std::uint64_t n = 1) { value_ += n; }
  Counter& operator++() {
    ++value_;
    return *this;
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0;
};

// A derived or measured real value (a rate, a ratio, a time), set at the end of a run.
class Value {
 public:
  void set(double v) { value_ = v; }
  double value() const { return value_; }

 private:
  double value_ = 0.0;
};

// Count, sum, minimum, maximum and mean (and standard deviation) of observed values.
class Distribution {
 public:
  void sample(double v, std::uint64_t weight = 1);
  std::uint64_t count() const { return count_; }
  double sum() const { return sum_; }
  double min() const { return count_ ? min_ : 0.0; }
  double max() const { return count_ ? max_ : 0.0; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double stddev() const;

 private:
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double sum_sq_ = 0.0;
  double min_ = 0.0;
  double max_ = 0.0;
};

// Fixed-width buckets over [lo, hi) with underflow and overflow buckets, plus a Distribution of
// the same values so the mean is exact.
class Histogram {
 public:
  Histogram(double lo, double hi, std::size_t buckets);
  void sample(double v, std::uint64_t weight = 1);
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  const std::vector<std::uint64_t>& buckets() const { return buckets_; }
  std::uint64_t underflow() const { return underflow_; }
  std::uint64_t overflow() const { return overflow_; }
  const Distribution& summary() const { return summary_; }

 private:
  double lo_;
  double hi_;
  double width_;
  std::vector<std::uint64_t> buckets_;
  std::uint64_t underflow_ = 0;
  std::uint64_t overflow_ = 0;
  Distribution summary_;
};

// Owns every statistic of a run. References returned by the register functions stay valid for the
// registry's lifetime. Registering a name twice, or a name that is a prefix group of another
// (e.g. "cache" and "cache.hits"), is a programming error and throws blursim::InternalError.
class Registry {
 public:
  Counter& counter(std::string name, std::string unit, std::string description);
  Value& value(std::string name, std::string unit, std::string description);
  Distribution& distribution(std::string name, std::string unit, std::string description);
  Histogram& histogram(std::string name, std::string unit, std::string description, double lo,
                       double hi, std::size_t buckets);

  // In registration order.
  const std::vector<Descriptor>& descriptors() const { return descriptors_; }
  bool contains(std::string_view name) const { return index_.count(std::string(name)) != 0; }

  // Look-ups by name for readers (tests, writers); throw InternalError if absent or of another
  // kind.
  const Counter& get_counter(std::string_view name) const;
  const Value& get_value(std::string_view name) const;
  const Distribution& get_distribution(std::string_view name) const;
  const Histogram& get_histogram(std::string_view name) const;

  // Adds to each counter of this registry in `group` ("raster": raster.*; a counter's own name:
  // that one) the same counter of `other` (for runs that share the work those counters count:
  // sim/pipeline/functional_pipeline.hpp, RunVariant). Throws InternalError if `other` lacks
  // one.
  void add_counters_from(const Registry& other, std::string_view group);

 private:
  struct Slot {
    Kind kind;
    std::size_t index;  // into the deque of that kind
  };
  void declare(std::string name, Kind kind, std::string unit, std::string description,
               std::size_t index);
  const Slot& find(std::string_view name, Kind kind) const;

  std::vector<Descriptor> descriptors_;
  std::map<std::string, Slot, std::less<>> index_;
  std::deque<Counter> counters_;
  std::deque<Value> values_;
  std::deque<Distribution> distributions_;
  std::deque<Histogram> histograms_;
};

}  // namespace blursim::stats
