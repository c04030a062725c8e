// An allocator for a frame's per-sample buffers (hundreds of MB) that leaves the values resize
// creates uninitialised: the buffers are then filled on every host thread, each touching (and
// so faulting in) its own rows, instead of one thread zeroing them all first. Only when memory
// is touched changes: no value does.
//
// Transparent huge pages (madvise) were tried and made a 1280x720x16 frame slower on the
// virtual machines this is developed on: the kernel's zeroing of fresh 2 MiB pages took 15% of
// the run, against 7% for all the faults of 4 KiB pages.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace blursim::kernel {

template <typename T>
struct FrameBufferAllocator {
  using value_type = T;
  FrameBufferAllocator() = default;
  template <typename U>
  explicit FrameBufferAllocator(const FrameBufferAllocator<U>& /*other*/) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    void* const p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t /*n*/) noexcept { std::free(p); }

  // Default-initialise: resize leaves trivial values unset instead of zeroing them. Construction
  // from arguments falls back to std::allocator_traits' placement new.
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }

  template <typename U>
  bool operator==(const FrameBufferAllocator<U>& /*other*/) const noexcept {
    return true;
  }
};

// A per-sample buffer of a frame.
template <typename T>
using FrameVector = std::vector<T, FrameBufferAllocator<T>>;

}  // namespace blursim::kernel
