// The error of a damaged or invalid trace: names the file, the chunk, the byte offset and the
// field, so a user can find the damage. The blursim command maps it to exit code 3.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace blursim::traces {

class TraceError : public std::runtime_error {
 public:
  explicit TraceError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace blursim::traces
