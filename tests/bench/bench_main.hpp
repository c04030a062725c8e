// The main() of benchmark programs that register their cases at run time (names built from
// parameters), so each file does not repeat Google Benchmark's start-up sequence.
#pragma once

#include <benchmark/benchmark.h>

namespace blursim::bench {

template <class Register>
int run_benchmarks(int argc, char** argv, Register register_all) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace blursim::bench
