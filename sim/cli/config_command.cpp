// `blursim config check FILE [--set key=value ...] [--json]`: validates a config (with its
// includes and overrides) and prints the resolved result: every key, defaults filled in.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "sim/cli/command_registry.hpp"
#include "sim/config/run_config.hpp"

namespace blursim::cli {
namespace {

struct CheckArgs {
  std::string file;
  std::vector<std::string> sets;
  bool json = false;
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
                  "Print {\"resolved\": {...}, \"yaml\": \"...\", \"hash\": \"...\"} for machines");
  check->callback([args] {
    const auto resolved = config::load_run_config(args->file, args->sets);
    const std::string yaml = config::resolved_yaml(resolved);
    if (args->json) {
      nlohmann::ordered_json out;
      out["resolved"] = config::run_schema().to_json(resolved);
      out["yaml"] = yaml;
      out["hash"] = config::config_hash(resolved);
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
