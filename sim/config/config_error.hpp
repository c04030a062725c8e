// A configuration error: what was expected, what was found, where (file:line:column) and under
// which key path. Config files give exit code 2; scene files (bad input data) give 3.
#pragma once

#include <string>

#include "models/common/errors.hpp"
#include "sim/config/source_location.hpp"

namespace blursim::config {

class ConfigError : public UserError {
 public:
  ConfigError(ExitCode code, const SourceLocation& where, const std::string& key_path,
              const std::string& message)
      : UserError(code, format(where, key_path, message)), where_(where), key_path_(key_path) {}
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }

 private:
  static std::string format(const SourceLocation& where, const std::string& key_path,
                            const std::string& message) {
    std::string s = where.str() + ": ";
    if (!key_path.empty()) s += "key `" + key_path + "`: ";
    return s + message;
  }
  SourceLocation where_;
  std::string key_path_;
};

}  // namespace blursim::config
