// The version policy of FORMAT.md: same major only; a newer minor's additions are ignored.
#include <gtest/gtest.h>

#include "tests/cpp/traces/format/expect_trace_error.hpp"
#include "tests/cpp/traces/format/sample_traces.hpp"
#include "traces/format/writer.hpp"

namespace blursim::traces::test {
namespace {

std::vector<RawChunk> sample_chunks() {
  return split(encode_trace(make_sample_trace(), {false, 3}));
}

TEST(TraceVersion, NewerMajorIsAClearError) {
  const std::string message = error_of(assemble(sample_chunks(), 2, 0));
  EXPECT_MENTIONS(message, "format version 2.0 is newer than this blursim reads (1.x)");
  EXPECT_MENTIONS(message, "upgrade blursim");
  EXPECT_MENTIONS(message, "version_major");
}

TEST(TraceVersion, OlderMajorAsksForARebuild) {
  const std::string message = error_of(assemble(sample_chunks(), 0, 9));
  EXPECT_MENTIONS(message, "older than this blursim reads");
  EXPECT_MENTIONS(message, "blursim trace build");
}

TEST(TraceVersion, NewerMinorIsReadIgnoringItsAdditions) {
  auto chunks = sample_chunks();
  for (RawChunk& chunk : chunks)
    chunk.payload.insert(chunk.payload.end(), {1, 2, 3, 4, 5, 6, 7, 8});
  chunks.insert(chunks.begin() + 1, RawChunk{"ANIM", 2, Bytes(40, 9)});
  Bytes bytes = assemble(chunks, 1, 3);
  poke(bytes, 12, std::uint32_t{1u << 7});  // a file flag from the future
  reseal(bytes);
  TraceFileInfo info;
  expect_same(make_sample_trace(), decode_trace(bytes, "x", &info));
  EXPECT_EQ(info.version_minor, 3);
  EXPECT_EQ(info.skipped_chunks, 1u);
}

TEST(TraceVersion, SameMinorRejectsExtraBytes) {
  auto chunks = sample_chunks();
  chunks[1].payload.insert(chunks[1].payload.end(), {0, 0, 0, 0});
  const std::string message = error_of(assemble(chunks));
  EXPECT_MENTIONS(message, "chunk FRAM #1");
  EXPECT_MENTIONS(message, "4 unexpected bytes after the last field");
  EXPECT_MENTIONS(message, "payload byte 120");
}

TEST(TraceVersion, SameMinorRejectsUnknownFileFlags) {
  Bytes bytes = assemble(sample_chunks());
  poke(bytes, 12, std::uint32_t{1u << 7});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "unknown file flag bits 0x00000080");
}

TEST(TraceVersion, CompressedFlagMustMatchTheChunks) {
  Bytes bytes = assemble(sample_chunks());
  poke(bytes, 12, std::uint32_t{1});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "the 'compressed' flag is set but 0 chunks are compressed");
}

}  // namespace
}  // namespace blursim::traces::test
