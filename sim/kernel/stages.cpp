#include "sim/kernel/stages.hpp"

#include "models/common/errors.hpp"

namespace blursim::kernel {

void check_rate(const std::string& unit, Rate rate) {
  if (rate.items == 0 || rate.cycles == 0) {
    throw UsageError("unit '" + unit + "': rate of " + std::to_string(rate.items) +
                     " items every " + std::to_string(rate.cycles) +
                     " cycles; both must be at least 1");
  }
}

}  // namespace blursim::kernel
