// Writer -> reader round trips are exact (bitwise floats), and writing is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/cpp/support/command.hpp"
#include "tests/cpp/traces/format/sample_traces.hpp"
#include "tests/cpp/traces/format/trace_bytes.hpp"
#include "traces/format/reader.hpp"
#include "traces/format/writer.hpp"

namespace blursim::traces::test {
namespace {

using blursim::test::read_text;
using blursim::test::TempDir;

const WriteOptions kRaw{false, 3};
const WriteOptions kZstd{true, 3};

TEST(TraceRoundTrip, UncompressedIsExact) {
  const Trace trace = make_sample_trace();
  const Bytes bytes = encode_trace(trace, kRaw);
  TraceFileInfo info;
  expect_same(trace, decode_trace(bytes, "sample.btrace", &info));
  EXPECT_FALSE(info.compressed());
  EXPECT_EQ(info.file_size, bytes.size());
  EXPECT_EQ(info.version_major, 1);
  EXPECT_EQ(info.version_minor, 0);
  EXPECT_EQ(info.stored_bytes, info.payload_bytes);
}

TEST(TraceRoundTrip, CompressedIsExactAndSmaller) {
  Trace trace = make_sample_trace();
  // A draw large enough for zstd to pay off.
  trace.frames[0].draws.push_back(make_draw("big", 0, 5000));
  const Bytes raw = encode_trace(trace, kRaw);
  const Bytes zstd = encode_trace(trace, kZstd);
  TraceFileInfo info;
  expect_same(trace, decode_trace(zstd, "sample.btrace", &info));
  EXPECT_TRUE(info.compressed());
  EXPECT_GT(info.compressed_chunks, 0u);
  EXPECT_LT(zstd.size(), raw.size());
  EXPECT_EQ(peek<std::uint32_t>(zstd, 12) & 1u, 1u) << "file flag 'compressed'";
  EXPECT_EQ(peek<std::uint32_t>(raw, 12), 0u);
}

TEST(TraceRoundTrip, EveryZstdLevelReadsBack) {
  const Trace trace = make_sample_trace();
  for (int level : {1, 9, 19})
    expect_same(trace, decode_trace(encode_trace(trace, {true, level}), "x"));
}

TEST(TraceRoundTrip, ThroughFiles) {
  TempDir dir;
  const Trace trace = make_sample_trace();
  write_trace(trace, dir / "a.btrace", kZstd);
  write_trace(trace, dir / "b.btrace", kRaw);
  expect_same(trace, read_trace(dir / "a.btrace"));
  expect_same(trace, read_trace(dir / "b.btrace"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.btrace.partial"));
}

TEST(TraceRoundTrip, SpecialFloatsAndVerticesBehindTheCamera) {
  Trace trace = make_sample_trace();
  Vertex& v = trace.frames[0].draws[0].vertices[2];
  v.clip_open = {std::numeric_limits<float>::max(), -std::numeric_limits<float>::min(), -0.0f,
                 0.0f};
  v.clip_close.w = -1e30f;  // behind the camera: valid geometry
  const Trace back = decode_trace(encode_trace(trace, kRaw), "x");
  expect_same(trace, back);
  EXPECT_TRUE(std::signbit(back.frames[0].draws[0].vertices[2].clip_open.z));
}

TEST(TraceRoundTrip, SmallestTrace) {
  Trace trace;
  trace.frames.resize(1);
  trace.frames[0].width = 1;
  trace.frames[0].height = 1;
  expect_same(trace, decode_trace(encode_trace(trace, kZstd), "x"));
}

TEST(TraceWriter, IsDeterministic) {
  const Trace trace = make_sample_trace();
  EXPECT_EQ(encode_trace(trace, kRaw), encode_trace(trace, kRaw));
  EXPECT_EQ(encode_trace(trace, kZstd), encode_trace(trace, kZstd));
  TempDir dir;
  write_trace(trace, dir / "1.btrace", kZstd);
  write_trace(make_sample_trace(), dir / "2.btrace", kZstd);
  EXPECT_EQ(read_text(dir / "1.btrace"), read_text(dir / "2.btrace"));
}

TEST(TraceWriter, FollowsTheSpecifiedLayout) {
  const Bytes bytes = encode_trace(make_sample_trace(), kRaw);
  const std::uint8_t magic[8] = {0x89, 'B', 'L', 'T', 'R', '\r', '\n', 0x1a};
  EXPECT_EQ(0, std::memcmp(bytes.data(), magic, 8));
  EXPECT_EQ(peek<std::uint16_t>(bytes, 8), 1);
  EXPECT_EQ(peek<std::uint16_t>(bytes, 10), 0);
  EXPECT_EQ(peek<std::uint64_t>(bytes, 16), bytes.size());
  EXPECT_EQ(bytes.size() % 8, 0u);
  std::string order;
  for (const ChunkView& c : list_chunks(bytes)) {
    order += c.type + " ";
    EXPECT_EQ(c.header % 8, 0u);
  }
  const std::string frame = "FRAM TEXR TEXR MATL DRAW DRAW DRAW ";
  EXPECT_EQ(order, "TRCE " + frame + frame + "FRAM MATL ");
  // The first vertex of the first draw, where FORMAT.md puts it: after 12 bytes and the name.
  const ChunkView draw = find_chunk(bytes, "DRAW");
  const std::size_t name = peek<std::uint32_t>(bytes, draw.payload + 12);
  const std::size_t vertex = draw.payload + 12 + 4 + ((name + 3) & ~std::size_t{3});
  const Trace trace = make_sample_trace();
  EXPECT_EQ(peek<float>(bytes, vertex + 28), trace.frames[0].draws[0].vertices[0].clip_close.w);
  EXPECT_EQ(peek<float>(bytes, vertex + 60), trace.frames[0].draws[0].vertices[0].color.b);
}

TEST(TraceWriter, UsesTheSpecifiedCrc32) {
  const char* check = "123456789";
  EXPECT_EQ(crc(reinterpret_cast<const std::uint8_t*>(check), 9), 0xCBF43926u);
}

TEST(TraceWriter, RefusesAnInvalidTrace) {
  Trace trace = make_sample_trace();
  trace.frames[1].draws[2].vertices[3].normal.y = std::nanf("");
  try {
    encode_trace(trace, kRaw);
    FAIL() << "expected a TraceError";
  } catch (const TraceError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("frame 1, draw 2 'wheel'"), std::string::npos) << message;
    EXPECT_NE(message.find("vertices[3].normal.y"), std::string::npos) << message;
  }
}

// A zstd level outside zstd's range is a TraceError naming the range, not std::invalid_argument
// (which the command would report as a bug).
TEST(TraceWriter, RefusesAZstdLevelOutsideZstdsRange) {
  const Trace trace = make_sample_trace();
  for (int level : {-1000000, 1000}) {
    try {
      encode_trace(trace, {true, level});
      FAIL() << "expected a TraceError for level " << level;
    } catch (const TraceError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("zstd compression level " + std::to_string(level)), std::string::npos)
          << message;
      EXPECT_NE(message.find("choose a level in that range"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace blursim::traces::test
