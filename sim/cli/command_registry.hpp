// Subcommands of the `blursim` command register themselves: a new subcommand is one file in
// sim/cli that calls BLURSIM_REGISTER_COMMAND, with no central list to edit.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace blursim::cli {

// Adds one subcommand (with its options and callback) to the application. The callback runs the
// command and throws blursim::UserError (or a subclass) on bad input; main maps it to an exit code.
using CommandInstaller = std::function<void(CLI::App& app)>;

struct CommandEntry {
  std::string name;
  int order;  // position in --help
  CommandInstaller install;
};

bool register_command(std::string name, int order, CommandInstaller install);
const std::vector<CommandEntry>& registered_commands();

}  // namespace blursim::cli

#define BLURSIM_CONCAT_INNER(a, b) a##b
#define BLURSIM_CONCAT(a, b) BLURSIM_CONCAT_INNER(a, b)
#define BLURSIM_REGISTER_COMMAND(name, order, installer)                          \
  [[maybe_unused]] static const bool BLURSIM_CONCAT(blursim_command_, __LINE__) = \
      ::blursim::cli::register_command(name, order, installer)
