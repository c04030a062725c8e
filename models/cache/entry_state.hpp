// The state of one way of the memoization cache (MODEL.md §6).
#pragma once

#include <cstdint>

namespace blursim {

enum class EntryState : std::uint8_t {
  empty,    // never allocated since construction or clear()
  pending,  // allocated on a miss; the quad is being shaded; never evicted
  valid,    // shaded colours present; may be evicted
};

}  // namespace blursim
