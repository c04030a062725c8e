// `blursim version`: the version and the git revision this binary was built from.
#include <CLI/CLI.hpp>

#include <iostream>

#include "sim/cli/command_registry.hpp"
#include "sim/kernel/build_info.hpp"

namespace {
void install(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the blursim version and git revision");
  cmd->callback([] {
    std::cout << "blursim " << blursim::kernel::build_version() << " (git "
              << blursim::kernel::build_git_revision() << ")\n";
  });
}
}  // namespace

BLURSIM_REGISTER_COMMAND("version", 90, install);
