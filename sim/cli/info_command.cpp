// `blursim info [--json]`: every configuration key (type, default, range, unit, meaning) and every
// statistic (name, kind, unit, meaning), from the same declarations the simulator uses.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

#include "sim/cli/command_registry.hpp"
#include "sim/cli/schema_catalog.hpp"
#include "sim/pipeline/run_statistics.hpp"

namespace blursim::cli {
namespace {

nlohmann::ordered_json keys_json(const std::vector<config::KeyInfo>& keys) {
  auto arr = nlohmann::ordered_json::array();
  for (const auto& k : keys)
    arr.push_back({{"path", k.path},
                   {"type", config::type_name(k.type)},
                   {"default", k.default_text},
                   {"range", k.range_text},
                   {"allowed", k.allowed},
                   {"unit", k.unit},
                   {"required", k.required},
                   {"doc", k.doc}});
  return arr;
}

void print_keys(const std::string& title, const std::vector<config::KeyInfo>& keys) {
  std::cout << title << "\n";
  std::size_t width = 0;
  for (const auto& k : keys) width = std::max(width, k.path.size());
  for (const auto& k : keys) {
    std::string type = config::type_name(k.type);
    if (!k.allowed.empty() && k.type == config::ValueType::choice) {
      type.clear();
      for (const auto& a : k.allowed) type += (type.empty() ? "" : "|") + a;
    }
    std::cout << "  " << k.path << std::string(width - k.path.size() + 2, ' ') << type
              << "  default " << k.default_text;
    if (!k.range_text.empty()) std::cout << "  range " << k.range_text;
    if (!k.unit.empty()) std::cout << "  unit " << k.unit;
    std::cout << "\n" << std::string(width + 4, ' ') << k.doc << "\n";
  }
  std::cout << "\n";
}

void install(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info",
      "List every configuration key and every statistic (type, default, range, unit, "
      "meaning)");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print as JSON for machines");
  cmd->callback([json] {
    stats::Registry registry;
    pipeline::declare_all_statistics(registry);
    if (*json) {
      nlohmann::ordered_json out;
      for (const auto& [name, keys] : schema_catalog()) out[name + "_keys"] = keys_json(keys);
      auto st = nlohmann::ordered_json::array();
      for (const auto& d : registry.descriptors())
        st.push_back({{"name", d.name},
                      {"kind", stats::kind_name(d.kind)},
                      {"unit", d.unit},
                      {"description", d.description}});
      out["statistics"] = st;
      std::cout << out.dump(2) << "\n";
      return;
    }
    for (const auto& [name, keys] : schema_catalog())
      print_keys(name + " keys (YAML, or --set key.path=value):", keys);
    std::cout << "statistics (stats.json, stats.csv):\n";
    for (const auto& d : registry.descriptors())
      std::cout << "  " << d.name << "  [" << stats::kind_name(d.kind) << ", " << d.unit << "]  "
                << d.description << "\n";
  });
}

}  // namespace
}  // namespace blursim::cli

BLURSIM_REGISTER_COMMAND("info", 10, blursim::cli::install);
