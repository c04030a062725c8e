// Where a configuration value came from: a file position, or a --set argument.
#pragma once

#include <string>

namespace blursim::config {

struct SourceLocation {
  std::string file;  // a path, or "--set" for command-line overrides
  int line = 0;      // 1-based; 0 when unknown (e.g. a missing key)
  int column = 0;    // 1-based

  // "file:line:column", or "file" when the position is unknown.
  std::string str() const {
    if (line <= 0) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

}  // namespace blursim::config
