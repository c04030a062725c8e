// Damaged and invalid files give a TraceError that names the file, the chunk, the byte offset and
// the field; none of them crashes or allocates from an unchecked count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include <zstd.h>

#include "tests/cpp/traces/format/expect_trace_error.hpp"
#include "tests/cpp/traces/format/sample_traces.hpp"
#include "traces/format/writer.hpp"

namespace blursim::traces::test {
namespace {

Bytes raw_sample() {
  return encode_trace(make_sample_trace(), {false, 3});
}
// Small enough for the exhaustive tests (every offset, every byte), large enough that zstd pays.
Bytes zstd_sample() {
  Trace trace = make_sample_trace();
  trace.frames[0].draws.push_back(make_draw("big", 0, 40));
  Bytes bytes = encode_trace(trace, {true, 3});
  EXPECT_EQ(peek<std::uint32_t>(bytes, 12), 1u) << "some chunk must be compressed";
  return bytes;
}

// The first vertex of the n-th DRAW chunk of an uncompressed file.
std::size_t first_vertex(const Bytes& bytes, int nth) {
  const ChunkView draw = find_chunk(bytes, "DRAW", nth);
  const std::size_t name = peek<std::uint32_t>(bytes, draw.payload + 12);
  return draw.payload + 16 + ((name + 3) & ~std::size_t{3});
}

TEST(DamagedTrace, TruncatedAtAnyOffset) {
  for (const Bytes& whole : {raw_sample(), zstd_sample()}) {
    // Every offset through the file header and the first chunks, then a stride prime to 8 so the
    // cuts land at every position within chunk headers, payloads and padding.
    for (std::size_t size = 1; size < whole.size(); size += size < 256 ? 1 : 11) {
      const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(size));
      const std::string message = error_of(cut);
      ASSERT_NE(message.find("truncated"), std::string::npos)
          << "cut at " << size << ": " << message;
      ASSERT_NE(message.find("bad.btrace"), std::string::npos) << message;
    }
  }
}

TEST(DamagedTrace, TruncationNamesTheChunkThatIsCut) {
  const Bytes whole = raw_sample();
  const ChunkView draw = find_chunk(whole, "DRAW", 1);
  const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(draw.payload + 10));
  const std::string message = error_of(cut);
  EXPECT_MENTIONS(message, "(DRAW) stored bytes");
  EXPECT_MENTIONS(message, "header says " + std::to_string(whole.size()) + " bytes");
}

TEST(DamagedTrace, FlippedPayloadByteIsACrcErrorNamingTheChunk) {
  for (const Bytes& whole : {raw_sample(), zstd_sample()}) {
    const auto chunks = list_chunks(whole);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      Bytes bytes = whole;
      bytes[chunks[i].payload + chunks[i].stored_size / 2] ^= 0x10;
      const std::string message = error_of(bytes);
      EXPECT_MENTIONS(message, "chunk " + chunks[i].type + " #" + std::to_string(i));
      EXPECT_MENTIONS(message, "at file offset " + std::to_string(chunks[i].header));
      EXPECT_MENTIONS(message, "payload_crc32");
      EXPECT_MENTIONS(message, "CRC32 mismatch");
    }
  }
}

TEST(DamagedTrace, FlippedChunkHeaderByteIsAHeaderCrcError) {
  Bytes bytes = raw_sample();
  const ChunkView frame = find_chunk(bytes, "FRAM", 1);
  bytes[frame.header + 9] ^= 0x01;  // stored_size
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "chunk header CRC32 mismatch");
  EXPECT_MENTIONS(message, "file offset " + std::to_string(frame.header));
  EXPECT_MENTIONS(message, "FRAM");
}

TEST(DamagedTrace, FlippedBitsAnywhereAreCaught) {
  for (const Bytes& whole : {raw_sample(), zstd_sample()}) {
    for (std::size_t i = 0; i < whole.size(); i += 3) {
      Bytes bytes = whole;
      bytes[i] ^= static_cast<std::uint8_t>(1u << (i % 8));
      ASSERT_FALSE(error_of(bytes).empty()) << "flip at " << i;
    }
  }
}

TEST(DamagedTrace, BadMagic) {
  Bytes bytes = raw_sample();
  bytes[1] = 'X';
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "bad magic");
  EXPECT_MENTIONS(message, "not a blursim trace");
  EXPECT_MENTIONS(error_of(Bytes{'P', 'K', 3, 4}), "bad magic");
  EXPECT_MENTIONS(error_of(Bytes{}), "empty");
}

TEST(DamagedTrace, TrailingBytes) {
  Bytes bytes = raw_sample();
  bytes.resize(bytes.size() + 8, 0);
  EXPECT_MENTIONS(error_of(bytes), "8 trailing bytes");
}

TEST(DamagedTrace, HugeVertexCount) {
  Bytes bytes = raw_sample();
  const ChunkView draw = find_chunk(bytes, "DRAW", 2);
  poke(bytes, draw.payload + 4, std::uint32_t{0xFFFFFFFF});
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "chunk DRAW #7");
  EXPECT_MENTIONS(message, "frame 0, draw 2");
  EXPECT_MENTIONS(message, "field 'vertex_count'");
  EXPECT_MENTIONS(message, "count 4294967295");
  EXPECT_MENTIONS(message, "payload byte 4 (file offset " + std::to_string(draw.payload + 4) + ")");
}

TEST(DamagedTrace, HugeCountsElsewhere) {
  {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "FRAM").payload + 112, std::uint32_t{0x7FFFFFFF});
    poke(bytes, find_chunk(bytes, "MATL").payload, std::uint32_t{0x7FFFFFFF});
    reseal(bytes);
    const std::string message = error_of(bytes);
    EXPECT_MENTIONS(message, "chunk MATL #4");
    EXPECT_MENTIONS(message, "field 'count': count 2147483647 needs 52 bytes each");
  }
  {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "TEXR").payload, std::uint64_t{1} << 62);
    reseal(bytes);
    EXPECT_MENTIONS(error_of(bytes), "field 'texel_bytes'");
  }
  {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "FRAM").payload + 116, std::uint32_t{1000000});
    reseal(bytes);
    const std::string message = error_of(bytes);
    EXPECT_MENTIONS(message, "field 'draw_count'");
    EXPECT_MENTIONS(message, "more chunks");
  }
  {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "TRCE").payload, std::uint32_t{0xFFFFFFFF});
    reseal(bytes);
    EXPECT_MENTIONS(error_of(bytes), "field 'frame_count'");
  }
  {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "DRAW").payload + 12, std::uint32_t{0xFFFFFFF0});  // name length
    reseal(bytes);
    EXPECT_MENTIONS(error_of(bytes), "field 'name'");
  }
}

TEST(DamagedTrace, CompressedPayloadSizeThatLies) {
  Bytes bytes = zstd_sample();
  ChunkView big{};
  for (const ChunkView& c : list_chunks(bytes)) {
    if (c.flags & 1u) big = c;
  }
  ASSERT_GT(big.stored_size, 0u);
  poke(bytes, big.header + 16, std::uint64_t{1} << 33);  // claims 8 GiB
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "field 'payload_size'");
  EXPECT_MENTIONS(message, "the zstd frame holds");
}

TEST(DamagedTrace, CompressedChunkWithoutContentSize) {
  // A zstd frame written by streaming has no content size; FORMAT.md requires one.
  Bytes bytes = raw_sample();
  auto chunks = split(bytes);
  RawChunk& frame = chunks[1];
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_contentSizeFlag, 0);
  Bytes packed(ZSTD_compressBound(frame.payload.size()));
  const std::size_t n = ZSTD_compress2(cctx, packed.data(), packed.size(), frame.payload.data(),
                                       frame.payload.size());
  ZSTD_freeCCtx(cctx);
  ASSERT_FALSE(ZSTD_isError(n));
  packed.resize(n);
  frame.payload = packed;
  frame.flags = 1;
  Bytes file = assemble(chunks);
  poke(file, 12, std::uint32_t{1});  // compressed
  // assemble() stores payload_size = stored size; the content-size check comes first.
  reseal(file);
  EXPECT_MENTIONS(error_of(file), "does not record its content size");
}

TEST(InvalidTrace, NanVertex) {
  Bytes bytes = raw_sample();
  const std::size_t vertex = first_vertex(bytes, 0) + 68;  // vertex 1
  poke(bytes, vertex + 12, std::nanf(""));                 // clip_open.w
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "chunk DRAW #5");
  EXPECT_MENTIONS(message, "frame 0, draw 0 'floor'");
  EXPECT_MENTIONS(message, "field 'vertices[1].clip_open.w'");
  EXPECT_MENTIONS(message, "is NaN");
  EXPECT_MENTIONS(message, "(file offset " + std::to_string(vertex + 12) + ")");
}

TEST(InvalidTrace, InfiniteAttribute) {
  Bytes bytes = raw_sample();
  poke(bytes, first_vertex(bytes, 1) + 48, -INFINITY);  // vertex 0 uv.y
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "field 'vertices[0].uv.y'");
  EXPECT_MENTIONS(message, "-inf");
}

TEST(InvalidTrace, VertexBehindTheCameraIsValid) {
  Bytes bytes = raw_sample();
  poke(bytes, first_vertex(bytes, 0) + 12, -3.0f);
  poke(bytes, first_vertex(bytes, 0) + 28, 0.0f);
  reseal(bytes);
  EXPECT_NO_THROW(decode_trace(bytes, "x"));
}

TEST(InvalidTrace, IndexOutOfRange) {
  Bytes bytes = raw_sample();
  const ChunkView draw = find_chunk(bytes, "DRAW", 0);  // 6 vertices, 12 indices
  const std::size_t index = draw.payload + draw.stored_size - 4;
  poke(bytes, index, std::uint32_t{6});
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "field 'indices[11]'");
  EXPECT_MENTIONS(message, "out of range: the draw has 6 vertices");
  EXPECT_MENTIONS(message, "(file offset " + std::to_string(index) + ")");
}

TEST(InvalidTrace, IndexCountNotATriangleList) {
  Bytes bytes = raw_sample();
  auto chunks = split(bytes);
  RawChunk& draw = chunks[5];
  draw.payload.resize(draw.payload.size() - 4);
  poke(draw.payload, 8, peek<std::uint32_t>(draw.payload, 8) - 1);
  EXPECT_MENTIONS(error_of(assemble(chunks)), "not a multiple of 3");
}

TEST(InvalidTrace, TextureSizes) {
  for (std::uint32_t width : {0u, 16385u}) {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "TEXR").payload + 8, width);
    reseal(bytes);
    const std::string message = error_of(bytes);
    EXPECT_MENTIONS(message, "chunk TEXR #2");
    EXPECT_MENTIONS(message, "texture 0 'albedo'");
    EXPECT_MENTIONS(message, "field 'width'");
    EXPECT_MENTIONS(message, "must be in [1, 16384]");
  }
}

TEST(InvalidTrace, TexelByteCountMismatch) {
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "TEXR", 1).payload + 12, std::uint32_t{6});  // height 5 -> 6
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "field 'texel_bytes'");
  EXPECT_MENTIONS(message, "2x6 texels need 192");
}

TEST(InvalidTrace, NonFiniteFloatTexel) {
  Bytes bytes = raw_sample();
  const ChunkView texture = find_chunk(bytes, "TEXR", 1);
  poke(bytes, texture.payload + texture.stored_size - 4, std::nanf(""));
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "field 'texels[9] (x 1, y 4)'");
}

TEST(InvalidTrace, UnknownMaterialIndex) {
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "DRAW", 1).payload, std::uint32_t{3});
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "chunk DRAW #6");
  EXPECT_MENTIONS(message, "field 'material'");
  EXPECT_MENTIONS(message, "the frame has 3 materials");
}

TEST(InvalidTrace, UnknownShaderKindAndEnums) {
  const std::size_t second_record = 4 + 48 + 4 + 8;  // after "unlit" (5 bytes, padded to 8)
  struct Case {
    std::size_t offset;
    std::string field;
  };
  for (const Case& c : {Case{4, "materials[0].shader"}, Case{4 + 24, "materials[0].sampler.wrap_s"},
                        Case{second_record + 36, "materials[1].sampler.min_filter"}}) {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "MATL").payload + c.offset, std::uint32_t{9});
    reseal(bytes);
    const std::string message = error_of(bytes);
    EXPECT_MENTIONS(message, "chunk MATL #4");
    EXPECT_MENTIONS(message, "field '" + c.field + "'");
    EXPECT_MENTIONS(message, "unknown value 9");
    EXPECT_MENTIONS(message, "payload byte " + std::to_string(c.offset));
  }
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "FRAM").payload + 44, std::uint32_t{7});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "field 'shutter.shape': unknown value 7");
  EXPECT_MENTIONS(error_of(bytes), "(known: 0 box, 1 tapered_box)");
  // The counts come from the enums' names tables: one past the last name is the first unknown.
  for (const auto& [offset, count, field] :
       {std::tuple{44u, shutter_shape_names.size(), "shutter.shape"},
        std::tuple{52u, aperture_shape_names.size(), "shutter.aperture_shape"}}) {
    Bytes last = raw_sample();
    poke(last, find_chunk(last, "FRAM").payload + offset, static_cast<std::uint32_t>(count - 1));
    reseal(last);
    EXPECT_NO_THROW(decode_trace(last, "ok.btrace")) << field;
    Bytes past = raw_sample();
    poke(past, find_chunk(past, "FRAM").payload + offset, static_cast<std::uint32_t>(count));
    reseal(past);
    EXPECT_MENTIONS(error_of(past),
                    std::string("field '") + field + "': unknown value " + std::to_string(count));
  }
}

TEST(InvalidTrace, BadTextureReference) {
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "MATL").payload + 4 + 20, std::int32_t{2});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "field 'materials[0].base_color_texture'");
}

TEST(InvalidTrace, FrameParameters) {
  struct Case {
    std::size_t offset;
    float value;
    std::string field;
  };
  for (const Case& c :
       {Case{24, 0.0f, "camera.near"}, Case{28, -1.0f, "camera.lens_radius"},
        Case{32, INFINITY, "camera.focus_distance"}, Case{48, 1.5f, "shutter.taper"},
        Case{100, std::nanf(""), "background.y"}}) {
    Bytes bytes = raw_sample();
    poke(bytes, find_chunk(bytes, "FRAM").payload + c.offset, c.value);
    reseal(bytes);
    const std::string message = error_of(bytes);
    EXPECT_MENTIONS(message, "chunk FRAM #1");
    EXPECT_MENTIONS(message, "field '" + c.field + "'");
  }
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "FRAM").payload + 8, std::uint32_t{0});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "field 'spp'");
}

// A taper the sampler cannot use is refused where it enters, naming the field: a shutter ramp
// longer than half the shutter would overlap the other ramp.
TEST(InvalidTrace, ShutterTaperAboveHalfTheShutter) {
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "FRAM").payload + 48, 0.75f);
  reseal(bytes);
  const std::string message = error_of(bytes);
  EXPECT_MENTIONS(message, "field 'shutter.taper'");
  EXPECT_MENTIONS(message, "must be in [0, 0.5]");
}

TEST(InvalidTrace, ChunkOutOfOrder) {
  auto chunks = split(raw_sample());
  std::swap(chunks[4], chunks[5]);  // DRAW before MATL
  const std::string message = error_of(assemble(chunks));
  EXPECT_MENTIONS(message, "chunk out of order: expected MATL");
  EXPECT_MENTIONS(message, "chunk DRAW #4");
}

TEST(InvalidTrace, UnknownRequiredChunk) {
  auto chunks = split(raw_sample());
  chunks.insert(chunks.begin() + 3, RawChunk{"XTRA", 0, Bytes(16, 1)});
  const std::string message = error_of(assemble(chunks));
  EXPECT_MENTIONS(message, "unknown chunk type 'XTRA' that is not marked optional");
  EXPECT_MENTIONS(message, "#3");
}

TEST(InvalidTrace, UnknownChunkFlag) {
  Bytes bytes = raw_sample();
  poke(bytes, find_chunk(bytes, "DRAW").header + 4, std::uint32_t{1u << 5});
  reseal(bytes);
  EXPECT_MENTIONS(error_of(bytes), "unknown chunk flag bits 0x00000020");
}

TEST(InvalidTrace, UnknownOptionalChunksAreSkipped) {
  auto chunks = split(raw_sample());
  chunks.insert(chunks.begin() + 5, RawChunk{"note", 2, Bytes(13, 7)});
  chunks.push_back(RawChunk{"\xff\x01zz", 2, Bytes{}});
  TraceFileInfo info;
  expect_same(make_sample_trace(), decode_trace(assemble(chunks), "x", &info));
  EXPECT_EQ(info.skipped_chunks, 2u);
}

TEST(InvalidTrace, MissingFileNamesIt) {
  try {
    read_trace("/nonexistent/dir/scene.btrace");
    FAIL();
  } catch (const TraceError& e) {
    EXPECT_MENTIONS(std::string(e.what()), "/nonexistent/dir/scene.btrace");
    EXPECT_MENTIONS(std::string(e.what()), "No such file");
  }
}

}  // namespace
}  // namespace blursim::traces::test
