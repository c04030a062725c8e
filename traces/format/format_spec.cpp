#include "traces/format/format_spec.hpp"

#include <cstdio>

namespace blursim::traces::spec {

std::string fourcc_name(std::uint32_t type) {
  std::string name;
  for (int i = 0; i < 4; ++i) {
    const auto byte = static_cast<unsigned>((type >> (8 * i)) & 0xffu);
    if (byte >= 0x20 && byte < 0x7f) {
      name += static_cast<char>(byte);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
      name += escaped;
    }
  }
  return name;
}

}  // namespace blursim::traces::spec
