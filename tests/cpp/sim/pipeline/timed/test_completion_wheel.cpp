// The shader array's completion wheel against the binary heap it replaced: random issues of
// quads with spans from one cycle to far past the ring (growth), idle jumps, and the count in
// flight and the earliest completion checked after every retirement.
#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <vector>

#include "models/common/split_mix64.hpp"
#include "sim/pipeline/timed/completion_wheel.hpp"

namespace blursim::pipeline::timed {
namespace {

TEST(CompletionWheel, AgreesWithAHeap) {
  for (const std::uint64_t longest : {3u, 40u, 300u, 100000u}) {
    SplitMix64 rng(longest);
    CompletionWheel wheel;
    std::priority_queue<kernel::Cycle, std::vector<kernel::Cycle>, std::greater<>> heap;
    kernel::Cycle now = 0;
    for (int step = 0; step < 100000; ++step) {
      // Mostly the next cycle, sometimes an idle stretch longer than any span.
      now += rng.next() % 16 == 0 ? 1 + rng.next() % (3 * longest) : rng.next() % 2;
      wheel.retire_until(now);
      while (!heap.empty() && heap.top() <= now) heap.pop();
      ASSERT_EQ(wheel.size(), heap.size()) << "step " << step;
      if (!heap.empty()) {
        ASSERT_EQ(wheel.earliest(), heap.top()) << "step " << step;
      }
      for (std::uint64_t k = rng.next() % 4; k > 0; --k) {
        const kernel::Cycle at = now + 1 + rng.next() % longest;
        wheel.add(at);
        heap.push(at);
      }
    }
  }
}

TEST(CompletionWheel, RefusesACompletionInThePast) {
  CompletionWheel wheel;
  wheel.retire_until(10);
  EXPECT_THROW(wheel.add(10), InternalError);
  wheel.add(11);
  EXPECT_EQ(wheel.earliest(), 11u);
}

}  // namespace
}  // namespace blursim::pipeline::timed
