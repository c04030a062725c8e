// The host thread pool (sim/kernel/threads.hpp): all n bodies run at once (they can meet at a
// barrier), each exactly once per call, over many calls and changing counts; a nested call
// declines; parallel_for visits every index once; the first exception comes back to the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <barrier>
#include <stdexcept>
#include <vector>

#include "sim/kernel/threads.hpp"

namespace blursim::kernel {
namespace {

class ThreadPool : public ::testing::Test {
 protected:
  void TearDown() override { set_threads(0); }
};

TEST_F(ThreadPool, EveryBodyRunsOnceAndAllRunAtOnce) {
  set_threads(7);
  for (int round = 0; round < 300; ++round) {
    const int n = 1 + round % 7;
    std::vector<std::atomic<int>> runs(static_cast<std::size_t>(n));
    std::barrier meet(n);  // deadlocks unless all n bodies run concurrently
    ASSERT_TRUE(run_on_threads(n, [&](int t) {
      ++runs[static_cast<std::size_t>(t)];
      meet.arrive_and_wait();
    }));
    for (int t = 0; t < n; ++t) ASSERT_EQ(runs[static_cast<std::size_t>(t)].load(), 1) << round;
  }
}

TEST_F(ThreadPool, DeclinesMoreThreadsThanSetAndNestedCalls) {
  set_threads(3);
  EXPECT_FALSE(run_on_threads(4, [](int) {}));
  std::atomic<int> nested_ran{0}, declined{0};
  ASSERT_TRUE(run_on_threads(3, [&](int) {
    if (!run_on_threads(2, [&](int) { ++nested_ran; })) ++declined;
  }));
  EXPECT_EQ(declined.load(), 3);
  EXPECT_EQ(nested_ran.load(), 0);
}

TEST_F(ThreadPool, ParallelForVisitsEveryIndexOnce) {
  for (const int threads : {1, 2, 5}) {
    set_threads(threads);
    for (const std::size_t count :
         {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> seen(count);
      parallel_for(count, [&](std::size_t i) { ++seen[i]; });
      for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(seen[i].load(), 1) << threads << " " << i;
    }
  }
}

TEST_F(ThreadPool, RethrowsABodysExceptionAfterAllReturn) {
  set_threads(4);
  std::atomic<int> finished{0};
  EXPECT_THROW(run_on_threads(4,
                              [&](int t) {
                                if (t == 2) throw std::runtime_error("body 2");
                                ++finished;
                              }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 3);
  // The pool is usable afterwards.
  std::atomic<int> ran{0};
  EXPECT_TRUE(run_on_threads(4, [&](int) { ++ran; }));
  EXPECT_EQ(ran.load(), 4);
}

}  // namespace
}  // namespace blursim::kernel
