// `blursim trace info` and `blursim trace validate`, run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cpp/support/command.hpp"
#include "tests/cpp/traces/format/expect_trace_error.hpp"
#include "tests/cpp/traces/format/known_frame.hpp"
#include "tests/cpp/traces/format/sample_traces.hpp"
#include "traces/format/writer.hpp"

namespace blursim::traces::test {
namespace {

using blursim::test::CommandResult;
using blursim::test::run_blursim;
using blursim::test::TempDir;

TEST(TraceCommand, ValidatePrintsOk) {
  TempDir dir;
  write_trace(make_sample_trace(), dir / "s.btrace");
  const CommandResult r = run_blursim("trace validate " + (dir / "s.btrace").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ok: ", 0), 0u) << r.out;
  EXPECT_MENTIONS(r.out, "3 frames, 6 draws");
}

TEST(TraceCommand, ValidateDamagedExitsThreeNamingChunkAndField) {
  TempDir dir;
  Bytes bytes = encode_trace(make_sample_trace(), {false, 3});
  const ChunkView draw = find_chunk(bytes, "DRAW", 1);
  bytes[draw.payload + 30] ^= 0xFF;
  write_bytes(dir / "crc.btrace", bytes);
  CommandResult r = run_blursim("trace validate " + (dir / "crc.btrace").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_MENTIONS(r.err, "crc.btrace: chunk DRAW #6");
  EXPECT_MENTIONS(r.err, "field 'payload_crc32'");
  EXPECT_TRUE(r.out.empty()) << r.out;

  bytes = encode_trace(make_sample_trace(), {false, 3});
  poke(bytes, draw.payload + 16 + 2 * 68 + 4, std::nanf(""));  // draw 1, vertex 2, clip_open.y
  reseal(bytes);
  write_bytes(dir / "nan.btrace", bytes);
  r = run_blursim("trace validate " + (dir / "nan.btrace").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_MENTIONS(r.err, "chunk DRAW #6");
  EXPECT_MENTIONS(r.err, "field 'vertices[2].clip_open.y'");
}

TEST(TraceCommand, MissingFileExitsThreeNamingIt) {
  for (const char* sub : {"validate", "info"}) {
    const CommandResult r = run_blursim(std::string("trace ") + sub + " /no/such/scene.btrace");
    EXPECT_EQ(r.exit_code, 3) << sub;
    EXPECT_MENTIONS(r.err, "/no/such/scene.btrace");
  }
}

TEST(TraceCommand, TraceNeedsASubcommand) {
  EXPECT_EQ(run_blursim("trace").exit_code, 2);
}

TEST(TraceCommand, InfoJsonOfAKnownFrame) {
  TempDir dir;
  const auto path = dir / "known.btrace";
  write_trace(make_known_trace(), path, {false, 3});
  const CommandResult r = run_blursim("trace info --json " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["file_size"], std::filesystem::file_size(path));
  EXPECT_EQ(info["format_version"], "1.0");
  EXPECT_EQ(info["compressed"], false);
  EXPECT_EQ(info["source"], "known");
  ASSERT_EQ(info["frames"].size(), 1u);
  const auto& frame = info["frames"][0];
  EXPECT_EQ(frame["viewport"]["width"], 100);
  EXPECT_EQ(frame["viewport"]["height"], 50);
  EXPECT_EQ(frame["spp"], 8);
  EXPECT_EQ(frame["draws"], 1);
  EXPECT_EQ(frame["triangles"], 1);
  EXPECT_EQ(frame["vertices"], 3);
  EXPECT_EQ(frame["materials"], 1);
  EXPECT_EQ(frame["textures"], 0);
  EXPECT_EQ(frame["effects"]["motion"], true);
  EXPECT_EQ(frame["effects"]["defocus"], true);
  EXPECT_EQ(frame["motion_px"]["vertices"], 2);
  EXPECT_DOUBLE_EQ(frame["motion_px"]["max"].get<double>(), kKnownMaxMotion);
  EXPECT_DOUBLE_EQ(frame["motion_px"]["mean"].get<double>(), kKnownMaxMotion / 2);
  EXPECT_EQ(frame["coc_px"]["positions"], 5);
  EXPECT_DOUBLE_EQ(frame["coc_px"]["min"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(frame["coc_px"]["max"].get<double>(), 12.5);
}

TEST(TraceCommand, InfoTextAndCompression) {
  TempDir dir;
  Trace trace = make_sample_trace();
  trace.frames[0].draws.push_back(make_draw("big", 0, 2000));
  write_trace(trace, dir / "z.btrace", {true, 3});
  CommandResult r = run_blursim("trace info " + (dir / "z.btrace").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_MENTIONS(r.out, "3 frames, format 1.0");
  EXPECT_MENTIONS(r.out, "zstd-compressed");
  EXPECT_MENTIONS(r.out, "frame 0: 64x48, 16 spp, 4 draws");
  r = run_blursim("trace info --json " + (dir / "z.btrace").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["compressed"], true);
}

}  // namespace
}  // namespace blursim::traces::test
