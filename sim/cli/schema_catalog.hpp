// The schemas `blursim info` documents: run configs now, scene files and others as they arrive.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/config/schema.hpp"

namespace blursim::cli {

// (name, keys) per kind of YAML file, e.g. ("config", run config keys); `info --json` names
// each list "<name>_keys".
std::vector<std::pair<std::string, std::vector<config::KeyInfo>>> schema_catalog();

}  // namespace blursim::cli
