// Reading one YAML file whose top level must be a map, with errors naming the file and position.
#pragma once

#include <filesystem>

#include "sim/config/scalar_parse.hpp"

namespace blursim::config {

// Throws ConfigError(code, ...) for a missing or unreadable file, an empty file, a YAML syntax
// error (with line and column) and a top level that is not a map. `what` names the kind of file
// in messages ("config", "scene", "sweep").
LocatedNode read_yaml_map(const std::filesystem::path& file, const char* what, ExitCode code);

}  // namespace blursim::config
