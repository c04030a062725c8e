#include "sim/io/stats_writer.hpp"

#include <cmath>
#include <fstream>

#include "models/common/errors.hpp"
#include "sim/config/scalar_parse.hpp"

namespace blursim::io {
namespace {

nlohmann::ordered_json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

std::string csv_number(double v) {
  return std::isfinite(v) ? config::format_real(v) : "";
}

nlohmann::ordered_json distribution_json(const stats::Distribution& d) {
  return {{"count", d.count()},     {"sum", number(d.sum())}, {"mean", number(d.mean())},
          {"min", number(d.min())}, {"max", number(d.max())}, {"stddev", number(d.stddev())}};
}

nlohmann::ordered_json provenance_json(const Provenance& p) {
  return {{"blursim_version", p.blursim_version},
          {"git_revision", p.git_revision},
          {"config_hash", p.config_hash},
          {"seed", p.seed},
          {"host", p.host},
          {"isa", p.isa},
          {"started_utc", p.started_utc},
          {"wall_seconds", number(p.wall_seconds)},
          {"peak_rss_bytes", p.peak_rss_bytes}};
}

// The node of a dotted name inside `root`, creating groups on the way.
nlohmann::ordered_json& slot(nlohmann::ordered_json& root, const std::string& name) {
  nlohmann::ordered_json* node = &root;
  std::size_t start = 0;
  for (auto dot = name.find('.'); dot != std::string::npos; dot = name.find('.', start)) {
    node = &(*node)[name.substr(start, dot - start)];
    start = dot + 1;
  }
  return (*node)[name.substr(start)];
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

nlohmann::ordered_json stats_json(const stats::Registry& registry, const Provenance& provenance) {
  nlohmann::ordered_json root;
  root["provenance"] = provenance_json(provenance);
  nlohmann::ordered_json& tree = root["stats"] = nlohmann::ordered_json::object();
  for (const auto& d : registry.descriptors()) {
    auto& node = slot(tree, d.name);
    switch (d.kind) {
      case stats::Kind::counter:
        node = registry.get_counter(d.name).value();
        break;
      case stats::Kind::value:
        node = number(registry.get_value(d.name).value());
        break;
      case stats::Kind::distribution:
        node = distribution_json(registry.get_distribution(d.name));
        break;
      case stats::Kind::histogram: {
        const auto& h = registry.get_histogram(d.name);
        const auto& s = h.summary();
        node = {{"lo", h.lo()},
                {"hi", h.hi()},
                {"buckets", h.buckets()},
                {"underflow", h.underflow()},
                {"overflow", h.overflow()},
                {"count", s.count()},
                {"mean", number(s.mean())},
                {"min", number(s.min())},
                {"max", number(s.max())}};
        break;
      }
    }
  }
  return root;
}

std::vector<std::pair<std::string, std::string>> stats_columns(const stats::Registry& registry,
                                                               const Provenance& p) {
  std::vector<std::pair<std::string, std::string>> cols = {
      {"provenance.blursim_version", p.blursim_version},
      {"provenance.git_revision", p.git_revision},
      {"provenance.config_hash", p.config_hash},
      {"provenance.seed", std::to_string(p.seed)},
      {"provenance.host", p.host},
      {"provenance.isa", p.isa},
      {"provenance.started_utc", p.started_utc},
      {"provenance.wall_seconds", csv_number(p.wall_seconds)},
      {"provenance.peak_rss_bytes", std::to_string(p.peak_rss_bytes)}};
  auto summary = [&](const std::string& name, const stats::Distribution& d) {
    cols.emplace_back(name + ".count", std::to_string(d.count()));
    cols.emplace_back(name + ".mean", csv_number(d.mean()));
    cols.emplace_back(name + ".min", csv_number(d.min()));
    cols.emplace_back(name + ".max", csv_number(d.max()));
  };
  for (const auto& d : registry.descriptors()) {
    switch (d.kind) {
      case stats::Kind::counter:
        cols.emplace_back(d.name, std::to_string(registry.get_counter(d.name).value()));
        break;
      case stats::Kind::value:
        cols.emplace_back(d.name, csv_number(registry.get_value(d.name).value()));
        break;
      case stats::Kind::distribution: {
        const auto& dist = registry.get_distribution(d.name);
        summary(d.name, dist);
        cols.emplace_back(d.name + ".stddev", csv_number(dist.stddev()));
        break;
      }
      case stats::Kind::histogram:
        summary(d.name, registry.get_histogram(d.name).summary());
        break;
    }
  }
  return cols;
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write " + tmp.string() + " (check the output folder)");
    out << text;
    out.flush();
    if (!out) throw InputError("writing " + tmp.string() + " failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw InputError("cannot rename " + tmp.string() + " to " + file.string() + ": " +
                     ec.message());
}

void write_stats_json(const std::filesystem::path& file, const stats::Registry& registry,
                      const Provenance& provenance) {
  write_file_atomically(file, stats_json(registry, provenance).dump(2) + "\n");
}

void write_stats_csv(const std::filesystem::path& file, const stats::Registry& registry,
                     const Provenance& provenance) {
  std::string header, row;
  bool first = true;
  for (const auto& [name, value] : stats_columns(registry, provenance)) {
    const char* sep = first ? "" : ",";
    header += sep + csv_field(name);
    row += sep + csv_field(value);
    first = false;
  }
  write_file_atomically(file, header + "\n" + row + "\n");
}

}  // namespace blursim::io
