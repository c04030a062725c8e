// `blursim config check FILE [--set key=value ...] [--json] [--strict]`: validates a config (with
// its includes and overrides) and prints the resolved result: every key, defaults filled in. A
// given key that has no effect is a warning on stderr (and in the JSON), an error with --strict.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "sim/cli/command_registry.hpp"
#include "sim/config/ineffective_keys.hpp"
#include "sim/config/run_config.hpp"

namespace blursim::cli {
namespace {

struct CheckArgs {
  std::string file;
  std::vector<std::string> sets;
  bool json = false;
  bool strict = false;
};

void install(CLI::App& app) {
  auto* config = app.add_subcommand("config", "Work with run configurations");
  config->require_subcommand(1);
  auto* check = config->add_subcommand(
      "check", "Validate a config and print the resolved result (every key, defaults filled in)");
  auto args = std::make_shared<CheckArgs>();
  check->add_option("FILE", args->file, "The config YAML")->required();
  check->add_option("--set", args->sets, "Override a key: --set key.path=value (repeatable)");
  check->add_flag("--json", args->json,
                  "Print {\"resolved\": {...}, \"yaml\": \"...\", \"hash\": \"...\", "
                  "\"warnings\": [...]} for machines");
  check->add_flag("--strict", args->strict,
                  "A key that has no effect where it is set is an error (exit 2) instead of a "
                  "warning");
  check->callback([args] {
    config::FlatValues given;
    const auto resolved = config::load_run_config(args->file, args->sets, &given);
    const auto warnings = config::ineffective_keys(resolved, given);
    config::report_warnings(warnings, args->strict, std::cerr);
    const std::string yaml = config::resolved_yaml(resolved);
    if (args->json) {
      nlohmann::ordered_json out;
      out["resolved"] = config::run_schema().to_json(resolved);
      out["yaml"] = yaml;
      out["hash"] = config::config_hash(resolved);
      out["warnings"] = nlohmann::ordered_json::array();
      for (const auto& w : warnings)
        out["warnings"].push_back({{"key", w.key}, {"where", w.where.str()}, {"message", w.str()}});
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << "# " << args->file << ": ok (config hash " << config::config_hash(resolved)
                << ")\n"
                << yaml;
    }
  });
}

}  // namespace
}  // namespace blursim::cli

BLURSIM_REGISTER_COMMAND("config", 20, blursim::cli::install);
