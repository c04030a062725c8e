// The worker threads of the host-parallel parts of a run. Only work whose iterations write
// disjoint memory runs in parallel, so every statistic and image is identical for any thread
// count: the sample pattern by pixel rows, triangle setup by triangles, coverage and depth by
// tile rows (each sample's depth tests stay in triangle order), the box-filter resolve by output
// rows; what depends on the order of the whole frame (the memoization cache, shading,
// statistics) stays on the calling thread.
//
// The threads are our own pool rather than OpenMP's: a waiting worker sleeps (a futex wait)
// instead of spinning. libgomp's workers spin between parallel regions, and on a machine whose
// cores are shared with other processes that spinning took the CPU from the threads doing the
// work: a 2-thread frame ran in twice the time of a sleeping pool's.
#pragma once

#include <cstddef>
#include <functional>

namespace blursim::kernel {

// n >= 1 threads; 0 = one per core this process may run on.
void set_threads(int n);
// The thread count parallel work uses now.
int threads();

// Runs body(t) for t in [0, n) on n threads at once, t = 0 on the calling thread, and returns
// when all have returned; the bodies may wait for each other (barriers). Returns false, having
// run nothing, when n threads are not available: n > threads(), or a call from inside a body
// (no nesting). The first exception a body throws is rethrown here after all have returned.
bool run_on_threads(int n, const std::function<void(int)>& body);

// body(i) for every i in [0, count), on threads() threads, each taking a contiguous block of
// indices; in sequence on the calling thread when nested or with one thread.
void parallel_for(std::size_t count, const std::function<void(std::size_t)>& body);

}  // namespace blursim::kernel
