// The worker threads of the host-parallel parts of a run (OpenMP). Only work whose iterations
// write disjoint memory runs in parallel, with a static schedule, so every statistic and image is
// identical for any thread count; what depends on order (the raster loop's depth tests, the
// memoization cache, shading) stays on the calling thread.
#pragma once

namespace blursim::kernel {

// n >= 1 threads; 0 = one per available core (OpenMP's default, or OMP_NUM_THREADS).
void set_threads(int n);
// The thread count parallel work uses now.
int threads();

}  // namespace blursim::kernel
