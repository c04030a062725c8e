#include "sim/kernel/clock_domain.hpp"

#include <cmath>
#include <sstream>

#include "models/common/errors.hpp"

namespace blursim::kernel {

ClockDomain::ClockDomain(std::string name, double mhz)
    : name_(std::move(name)), khz_(0), period_(0) {
  // 10^6 MHz is a 1 ps period, the finest the time base resolves.
  if (!(mhz > 0.0) || !(mhz <= 1e6)) {
    std::ostringstream message;
    message << "clock domain '" << name_ << "': frequency " << mhz
            << " MHz is out of range; give a frequency in (0, 1000000] MHz";
    throw UsageError(message.str());
  }
  khz_ = static_cast<std::uint64_t>(std::llround(mhz * 1000.0));
  if (khz_ == 0) {
    std::ostringstream message;
    message << "clock domain '" << name_ << "': frequency " << mhz
            << " MHz rounds to 0 kHz; give at least 0.001 MHz";
    throw UsageError(message.str());
  }
  if (kPicosecondsPerMillisecond % khz_ == 0) period_ = kPicosecondsPerMillisecond / khz_;
}

}  // namespace blursim::kernel
