#include "sim/cli/schema_catalog.hpp"

#include "sim/config/run_config.hpp"
#include "sim/config/scene_file.hpp"

namespace blursim::cli {

std::vector<std::pair<std::string, std::vector<config::KeyInfo>>> schema_catalog() {
  return {{"config", config::run_schema().describe()}, {"scene", config::scene_keys()}};
}

}  // namespace blursim::cli
