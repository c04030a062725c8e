// The completion cycles of the shader array's quads in flight, counted per cycle on a ring (a
// timing wheel) as long as the longest span from now to a completion. A quad's completion is
// its issue cycle plus its own cost plus the latency, so completions arrive out of order; a
// binary heap of them cost a sift of eight levels a quad at the default 256 in flight, the
// shader array's largest cost in cycle mode. The ring does the same in O(1) a quad: the count
// still in flight and the earliest completion are those the heap gave.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "models/common/errors.hpp"
#include "sim/kernel/clock_domain.hpp"

namespace blursim::pipeline::timed {

class CompletionWheel {
 public:
  // Quads completing after the last `retire_until` (completed ones are not counted).
  std::uint64_t size() const { return size_; }

  // A quad completing at cycle `at`, later than the last retire_until's cycle.
  void add(kernel::Cycle at) {
    if (at <= retired_) throw InternalError("completion wheel: a completion in the past");
    if (at - retired_ >= ring_.size()) grow(at - retired_);
    ++ring_[at & mask()];
    ++size_;
    if (at > last_) last_ = at;
  }
  // Forgets the quads completing at or before cycle `now` (not earlier than the last call's).
  void retire_until(kernel::Cycle now) {
    if (now <= retired_) return;
    // Past the latest completion every slot is zero already (an idle stretch costs nothing).
    const kernel::Cycle end = size_ == 0 ? retired_ : std::min(now, last_);
    for (kernel::Cycle c = retired_ + 1; c <= end; ++c) {
      std::uint32_t& n = ring_[c & mask()];
      size_ -= n;
      n = 0;
    }
    retired_ = now;
  }
  // The earliest completion still counted; requires size() > 0.
  kernel::Cycle earliest() const {
    for (kernel::Cycle c = retired_ + 1;; ++c)
      if (ring_[c & mask()] != 0) return c;
  }

 private:
  std::uint64_t mask() const { return ring_.size() - 1; }
  // Room for completions up to `span` cycles after the retired one.
  void grow(kernel::Cycle span) {
    std::size_t n = ring_.size();
    while (n <= span) n *= 2;
    std::vector<std::uint32_t> bigger(n, 0);
    for (kernel::Cycle c = retired_ + 1; c <= last_ && size_ != 0; ++c)
      bigger[c & (n - 1)] = ring_[c & mask()];
    ring_.swap(bigger);
  }

  std::vector<std::uint32_t> ring_ = std::vector<std::uint32_t>(64, 0);  // a power of two
  std::uint64_t size_ = 0;
  kernel::Cycle retired_ = 0;  // every completion at or before it is forgotten
  kernel::Cycle last_ = 0;     // the latest completion added
};

}  // namespace blursim::pipeline::timed
