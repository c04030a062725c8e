#include "sim/kernel/stats.hpp"

#include <algorithm>
#include <cmath>

#include "models/common/errors.hpp"

namespace blursim::stats {

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::counter:
      return "counter";
    case Kind::value:
      return "value";
    case Kind::distribution:
      return "distribution";
    case Kind::histogram:
      return "histogram";
  }
  return "unknown";
}

void Distribution::sample(double v, std::uint64_t weight) {
  if (weight == 0) return;
  const double w = static_cast<double>(weight);
  if (count_ == 0) {
    min_ = v;
    max_ = v;
  } else {
    min_ = std::min(min_, v);
    max_ = std::max(max_, v);
  }
  count_ += weight;
  sum_ += w * v;
  sum_sq_ += w * v * v;
}

double Distribution::stddev() const {
  if (count_ < 2) return 0.0;
  const double n = static_cast<double>(count_);
  const double var = (sum_sq_ - sum_ * sum_ / n) / (n - 1.0);
  return var > 0.0 ? std::sqrt(var) : 0.0;
}

Histogram::Histogram(double lo, double hi, std::size_t buckets)
    : lo_(lo), hi_(hi), width_((hi - lo) / static_cast<double>(buckets)), buckets_(buckets, 0) {
  if (!(hi > lo) || buckets == 0) throw InternalError("histogram needs hi > lo and buckets > 0");
}

void Histogram::sample(double v, std::uint64_t weight) {
  summary_.sample(v, weight);
  if (!(v >= lo_)) {  // NaN counts as underflow rather than corrupting an index
    underflow_ += weight;
  } else if (v >= hi_) {
    overflow_ += weight;
  } else {
    auto i = static_cast<std::size_t>((v - lo_) / width_);
    buckets_[std::min(i, buckets_.size() - 1)] += weight;
  }
}

void Registry::declare(std::string name, Kind kind, std::string unit, std::string description,
                       std::size_t index) {
  if (name.empty() || name.front() == '.' || name.back() == '.' ||
      name.find("..") != std::string::npos)
    throw InternalError("statistic name '" + name + "' is not a dotted path");
  if (index_.count(name)) throw InternalError("statistic '" + name + "' registered twice");
  // A name may not be both a leaf and a group: JSON nesting would be ambiguous.
  for (const auto& d : descriptors_) {
    const auto& a = d.name.size() < name.size() ? d.name : name;
    const auto& b = d.name.size() < name.size() ? name : d.name;
    if (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '.')
      throw InternalError("statistic '" + name + "' clashes with group '" + d.name + "'");
  }
  index_.emplace(name, Slot{kind, index});
  descriptors_.push_back({std::move(name), kind, std::move(unit), std::move(description)});
}

Counter& Registry::counter(std::string name, std::string unit, std::string description) {
  declare(std::move(name), Kind::counter, std::move(unit), std::move(description),
          counters_.size());
  return counters_.emplace_back();
}

Value& Registry::value(std::string name, std::string unit, std::string description) {
  declare(std::move(name), Kind::value, std::move(unit), std::move(description), values_.size());
  return values_.emplace_back();
}

Distribution& Registry::distribution(std::string name, std::string unit, std::string description) {
  declare(std::move(name), Kind::distribution, std::move(unit), std::move(description),
          distributions_.size());
  return distributions_.emplace_back();
}

Histogram& Registry::histogram(std::string name, std::string unit, std::string description,
                               double lo, double hi, std::size_t buckets) {
  Histogram h(lo, hi, buckets);  // validate before declaring
  declare(std::move(name), Kind::histogram, std::move(unit), std::move(description),
          histograms_.size());
  return histograms_.emplace_back(std::move(h));
}

const Registry::Slot& Registry::find(std::string_view name, Kind kind) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw InternalError("no statistic named '" + std::string(name) + "'");
  if (it->second.kind != kind)
    throw InternalError("statistic '" + std::string(name) + "' is a " + kind_name(it->second.kind) +
                        ", not a " + kind_name(kind));
  return it->second;
}

void Registry::add_counters_from(const Registry& other, const std::string_view group) {
  for (const Descriptor& d : descriptors_) {
    const bool in_group = d.name.compare(0, group.size(), group) == 0 &&
                          (d.name.size() == group.size() || d.name[group.size()] == '.');
    if (d.kind != Kind::counter || !in_group) continue;
    counters_[find(d.name, Kind::counter).index].add(other.get_counter(d.name).value());
  }
}

const Counter& Registry::get_counter(std::string_view name) const {
  return counters_[find(name, Kind::counter).index];
}
const Value& Registry::get_value(std::string_view name) const {
  return values_[find(name, Kind::value).index];
}
const Distribution& Registry::get_distribution(std::string_view name) const {
  return distributions_[find(name, Kind::distribution).index];
}
const Histogram& Registry::get_histogram(std::string_view name) const {
  return histograms_[find(name, Kind::histogram).index];
}

}  // namespace blursim::stats
