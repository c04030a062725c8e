// Subcommands of the `blursim` command register themselves: a new subcommand is one file in
// sim/cli that calls BLURSIM_REGISTER_COMMAND, with no central list to edit.
#pragma once

#include <functional>

#include "models/common/registry.hpp"

namespace CLI {
class App;
}

namespace blursim::cli {

// Adds one subcommand (with its options and callback) to the application. The callback runs the
// command and throws blursim::UserError (or a subclass) on bad input; main maps it to an exit code.
using CommandInstaller = std::function<void(CLI::App& app)>;

// `order` is the position in --help.
using CommandRegistry = Registry<CommandInstaller>;

}  // namespace blursim::cli

#define BLURSIM_REGISTER_COMMAND(name, order, installer) \
  BLURSIM_REGISTER(::blursim::cli::CommandRegistry, name, order, installer)
