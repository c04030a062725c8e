// The error of a scene that cannot be built: a glTF file that is damaged or uses something the
// importer cannot do, or a scene description with an invalid value. The message names the file
// and the element (mesh, primitive, accessor, node, image, ...) so a user can find the problem.
// It derives from TraceError so the blursim command maps it to exit code 3 like a damaged trace.
#pragma once

#include <string>

#include "traces/format/trace_error.hpp"

namespace blursim::traces {

class ImportError : public TraceError {
 public:
  explicit ImportError(const std::string& message) : TraceError(message) {}
};

}  // namespace blursim::traces
