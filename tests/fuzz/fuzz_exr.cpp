// libFuzzer harness: an OpenEXR file read as `blursim image compare` reads its images.
#include <cstddef>
#include <cstdint>
#include <span>

#include "sim/io/image.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace blursim;
  const auto file = fuzz::write_temp("image.exr", std::span(data, size));
  fuzz::expect_clean([&] { (void)io::read_exr(file); });
  return 0;
}
