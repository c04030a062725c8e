#include "sim/kernel/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace blursim::kernel {
namespace {

int available_cores() {
#if defined(__linux__)
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
#endif
  return std::max(1u, std::thread::hardware_concurrency());
}

// Workers started on first use, one fewer than the largest n asked for (the caller is thread 0).
// A job (the body, its thread count) is published with a new generation number under the mutex,
// and a worker reads all three together, so it runs each generation at most once and only a job
// that includes it; it counts itself out in `running`, and the caller sleeps until that reaches
// zero. Waits are std::atomic waits, which sleep in the kernel.
class Pool {
 public:
  ~Pool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      generation_.fetch_add(1);
    }
    generation_.notify_all();
    for (auto& t : workers_) t.join();
  }

  bool run(int n, const std::function<void(int)>& body) {
    if (n <= 1) {
      if (n == 1) body(0);
      return true;
    }
    bool idle = false;
    if (!busy_.compare_exchange_strong(idle, true)) return false;  // nested
    grow(n - 1);
    error_ = nullptr;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      job_ = &body;
      threads_in_job_ = n;
      running_.store(n - 1);
      generation_.fetch_add(1);
    }
    generation_.notify_all();
    try {
      body(0);
    } catch (...) {
      record(std::current_exception());
    }
    for (int r = running_.load(); r != 0; r = running_.load()) running_.wait(r);
    const std::exception_ptr error = error_;
    busy_.store(false);
    if (error) std::rethrow_exception(error);
    return true;
  }

 private:
  void grow(int workers) {
    while (static_cast<int>(workers_.size()) < workers) {
      const int index = static_cast<int>(workers_.size()) + 1;
      workers_.emplace_back([this, index, done = generation_.load()]() mutable {
        for (;;) {
          generation_.wait(done);
          std::unique_lock<std::mutex> lock(mutex_);
          if (stop_) return;
          done = generation_.load();
          const std::function<void(int)>* const job = job_;
          const int n = threads_in_job_;
          lock.unlock();
          if (index >= n) continue;
          try {
            (*job)(index);
          } catch (...) {
            record(std::current_exception());
          }
          if (running_.fetch_sub(1) == 1) running_.notify_all();
        }
      });
    }
  }
  void record(std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    if (!error_) error_ = std::move(e);
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;  // guards the job, its thread count, stop_ and generation changes
  std::atomic<std::uint64_t> generation_{0};
  const std::function<void(int)>* job_ = nullptr;
  int threads_in_job_ = 0;
  bool stop_ = false;
  std::atomic<int> running_{0};
  std::atomic<bool> busy_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

Pool& pool() {
  static Pool p;
  return p;
}

std::atomic<int> configured{0};  // 0: one per core

}  // namespace

void set_threads(int n) {
  configured.store(n > 0 ? n : 0);
}

int threads() {
  const int n = configured.load();
  return n > 0 ? n : available_cores();
}

bool run_on_threads(int n, const std::function<void(int)>& body) {
  if (n > threads()) return false;
  return pool().run(n, body);
}

void parallel_for(std::size_t count, const std::function<void(std::size_t)>& body) {
  const auto n =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads()), count));
  const auto block = [&](int t) {
    const std::size_t first = count * static_cast<std::size_t>(t) / static_cast<std::size_t>(n);
    const std::size_t last = count * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(n);
    for (std::size_t i = first; i < last; ++i) body(i);
  };
  if (n <= 1 || !pool().run(n, block))
    for (std::size_t i = 0; i < count; ++i) body(i);
}

}  // namespace blursim::kernel
