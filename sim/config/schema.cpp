#include "sim/config/schema.hpp"

namespace blursim::config {

const char* type_name(ValueType type) {
  switch (type) {
    case ValueType::boolean:
      return "bool";
    case ValueType::integer:
      return "integer";
    case ValueType::real:
      return "real";
    case ValueType::text:
      return "string";
    case ValueType::choice:
      return "choice";
    case ValueType::path:
      return "path";
    case ValueType::vector:
      return "vector";
    case ValueType::record_list:
      return "list";
  }
  return "unknown";
}

}  // namespace blursim::config
