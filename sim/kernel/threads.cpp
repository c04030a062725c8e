#include "sim/kernel/threads.hpp"

#include <omp.h>

namespace blursim::kernel {

void set_threads(int n) {
  omp_set_num_threads(n > 0 ? n : omp_get_num_procs());
}

int threads() {
  return omp_get_max_threads();
}

}  // namespace blursim::kernel
