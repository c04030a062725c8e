#include "sim/kernel/threads.hpp"

#include <omp.h>

namespace blursim::kernel {

// 0 leaves OpenMP's own choice in place, which honours OMP_NUM_THREADS and otherwise takes the
// cores this process may run on.
void set_threads(int n) {
  if (n > 0) omp_set_num_threads(n);
}

int threads() {
  return omp_get_max_threads();
}

}  // namespace blursim::kernel
