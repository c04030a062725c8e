// A raster unit's shading mapper: up to lookups_per_cycle lookups per cycle, in order, with the
// outcomes the functional cache decided. A hit sends its sample to the ROP hit_latency cycles
// later. A miss takes a pending entry (at pending_limit the mapper stalls) and sends the quad to
// the shader array. A hit on a quad the shaders have not finished (timing.hits_on_pending) does
// not stall the mapper: its sample waits with the pending entry, and goes to the ROP with the
// miss's sample when the quad's completion comes back and frees the entry.
//
// The pending entries are the timed model's alone: the functional cache allocates every miss
// valid at once, so quads in flight never change what it evicts (MODEL.md §9 allows the
// difference only the other way round).
#pragma once

#include <cstdint>
#include <deque>

#include "sim/pipeline/timed/pending_quads.hpp"
#include "sim/pipeline/timed/timed_unit.hpp"
#include "sim/pipeline/timed/work_records.hpp"

namespace blursim::pipeline::timed {

class Mapper final : public TimedUnit {
 public:
  Mapper(kernel::Engine& e, const kernel::ClockDomain& c, Timeline* t, std::uint32_t units,
         std::uint32_t unit, const TimingParams& p, Feed& feed, kernel::Fifo<LookupBatch>& in,
         kernel::Fifo<Completion>& done, kernel::Fifo<QuadItem>& to_shader,
         kernel::Fifo<Samples>& to_rop);

  // This unit's part of timing.hits_on_pending and timing.pending_limit_stalls.
  std::uint64_t hits_on_pending() const { return hits_on_pending_; }
  std::uint64_t pending_limit_stalls() const { return limit_stalls_; }

 protected:
  kernel::Next work(kernel::Cycle now) override;

 private:
  static constexpr std::uint32_t kHitRateWindow = 256;  // lookups per timeline hit-rate point

  const TimingParams& p_;
  std::uint32_t unit_;
  std::deque<LookupRecord>& lookups_;  // this raster unit's
  kernel::Fifo<LookupBatch>& in_;
  kernel::Fifo<Completion>& done_;
  kernel::Fifo<QuadItem>& to_shader_;
  kernel::Fifo<Samples>& to_rop_;
  PendingQuads pending_quads_;
  std::uint64_t available_ = 0;  // lookups whose tile has reached the mapper
  std::uint32_t pending_ = 0;    // quads issued and not completed, keyed or not
  bool limited_ = false;
  std::uint64_t hits_on_pending_ = 0, limit_stalls_ = 0;
  std::uint32_t hit_rate_counter_ = 0, window_lookups_ = 0, window_hits_ = 0;
};

}  // namespace blursim::pipeline::timed
