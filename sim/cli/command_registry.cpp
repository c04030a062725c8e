#include "sim/cli/command_registry.hpp"

#include <algorithm>

namespace blursim::cli {
namespace {
// A function-local static avoids the static-initialisation-order problem between the files that
// register commands.
std::vector<CommandEntry>& entries() {
  static std::vector<CommandEntry> list;
  return list;
}
}  // namespace

bool register_command(std::string name, int order, CommandInstaller install) {
  auto& list = entries();
  list.push_back({std::move(name), order, std::move(install)});
  std::stable_sort(list.begin(), list.end(),
                   [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  return true;
}

const std::vector<CommandEntry>& registered_commands() {
  return entries();
}

}  // namespace blursim::cli
