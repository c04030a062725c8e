// The worker threads of the host-parallel parts of a run (OpenMP). Only work whose iterations
// write disjoint memory runs in parallel, so every statistic and image is identical for any
// thread count: the sample pattern by pixel rows, triangle setup by triangles, coverage and depth
// by tile rows (each sample's depth tests stay in triangle order), the box-filter resolve by
// output rows; what depends on the order of the whole frame (the memoization cache, shading,
// statistics) stays on the calling thread.
#pragma once

namespace blursim::kernel {

// n >= 1 threads; 0 = one per available core (OpenMP's default, or OMP_NUM_THREADS).
void set_threads(int n);
// The thread count parallel work uses now.
int threads();

}  // namespace blursim::kernel
