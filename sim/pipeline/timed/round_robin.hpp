// Round-robin arbitration over a unit's input FIFOs (one per raster unit), so that no raster unit
// starves the others at a shared unit (the shader array, the ROP).
#pragma once

#include <cstddef>
#include <vector>

#include "sim/kernel/fifo.hpp"

namespace blursim::pipeline::timed {

// The first FIFO from `next` on that has an item, with `next` moved past it; nullptr when none
// has one.
template <class T>
kernel::Fifo<T>* next_ready(const std::vector<kernel::Fifo<T>*>& inputs, std::size_t& next) {
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const std::size_t i = (next + k) % inputs.size();
    if (inputs[i]->can_pop()) {
      next = (i + 1) % inputs.size();
      return inputs[i];
    }
  }
  return nullptr;
}

}  // namespace blursim::pipeline::timed
