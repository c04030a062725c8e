// The message of the TraceError that decoding `bytes` throws (a test failure if none).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "tests/cpp/traces/format/trace_bytes.hpp"
#include "traces/format/reader.hpp"

namespace blursim::traces::test {

inline std::string error_of(const Bytes& bytes, const std::string& name = "bad.btrace") {
  try {
    decode_trace(bytes, name);
  } catch (const TraceError& e) {
    return e.what();
  }
  ADD_FAILURE() << "decoding succeeded but should have failed";
  return {};
}

#define EXPECT_MENTIONS(message, text)               \
  EXPECT_NE((message).find(text), std::string::npos) \
      << "missing '" << (text) << "' in: " << (message)

}  // namespace blursim::traces::test
