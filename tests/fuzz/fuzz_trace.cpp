// libFuzzer harness: a trace file (traces/FORMAT.md) read and validated from memory, as `blursim
// trace validate` and `trace info` do, then written again and re-read: a trace the reader accepts
// must survive the writer unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "tests/fuzz/fuzz_support.hpp"
#include "traces/format/reader.hpp"
#include "traces/format/trace_summary.hpp"
#include "traces/format/validate.hpp"
#include "traces/format/writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace blursim::traces;
  blursim::fuzz::expect_clean([&] {
    TraceFileInfo info;
    const Trace trace = decode_trace(std::span(data, size), "fuzz.btrace", &info);
    validate(trace, "fuzz.btrace");
    for (const Frame& frame : trace.frames) (void)summarize(frame);
    // The writer validates too; whatever the reader accepted it must accept, and read back.
    const auto bytes = encode_trace(trace, WriteOptions{.compress = false});
    const Trace again = decode_trace(bytes, "fuzz-rewritten.btrace");
    if (encode_trace(again, WriteOptions{.compress = false}) != bytes) std::abort();
  });
  return 0;
}
