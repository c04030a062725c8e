#include "sim/cli/schema_catalog.hpp"

#include "sim/config/run_config.hpp"

namespace blursim::cli {

std::vector<std::pair<std::string, std::vector<config::KeyInfo>>> schema_catalog() {
  return {{"config", config::run_schema().describe()}};
}

}  // namespace blursim::cli
