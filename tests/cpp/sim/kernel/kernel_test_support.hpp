// Shared helpers of the kernel tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include "sim/kernel/engine.hpp"
#include "sim/kernel/unit.hpp"

namespace blursim::kernel::testing {

// Every cycle of the run is charged to exactly one state.
inline void expect_accounts_for(const Unit& unit, const Engine& engine) {
  EXPECT_EQ(unit.busy_cycles() + unit.starved_cycles() + unit.blocked_cycles(),
            engine.cycles(unit.clock()))
      << unit.name() << ": busy " << unit.busy_cycles() << ", starved " << unit.starved_cycles()
      << ", blocked " << unit.blocked_cycles();
}

inline std::uint64_t ceil_div(std::uint64_t a, std::uint64_t b) {
  return (a + b - 1) / b;
}

}  // namespace blursim::kernel::testing
