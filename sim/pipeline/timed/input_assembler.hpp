// The input assembler: takes the queued triangles at timing.input_assembler.triangles_per_cycle
// and hands them to setup.
#pragma once

#include <cstdint>

#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class InputAssembler final : public TimedUnit {
 public:
  InputAssembler(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, Feed& feed,
                 kernel::Fifo<TriItem>& out, std::uint32_t rate);

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  Feed& feed_;
  kernel::Fifo<TriItem>& out_;
  std::uint32_t rate_;
};

}  // namespace blursim::pipeline::timed
