// Runs of a scene sequence: the frames are simulated in order, each (with the caches flushed
// between frames) exactly as a run of that frame alone; frames.csv holds each frame's counts,
// which sum to stats.json's totals; cache.across_frames: carry keeps the caches' entries, which
// the next frame's quads never hit.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cpp/support/command.hpp"
#include "traces/format/reader.hpp"
#include "traces/format/writer.hpp"

namespace blursim::pipeline {
namespace {

const std::string kSource = BLURSIM_SOURCE_DIR;

// frames.csv as one map per frame, column -> count.
std::vector<std::map<std::string, std::uint64_t>> frame_rows(const std::filesystem::path& file) {
  std::istringstream in(test::read_text(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, std::uint64_t>> rows;
  while (std::getline(in, line)) {
    auto& row = rows.emplace_back();
    std::istringstream cells(line);
    for (const std::string& name : names) {
      std::string cell;
      std::getline(cells, cell, ',');
      row[name] = std::stoull(cell);
    }
  }
  return rows;
}

std::uint64_t total(const nlohmann::json& stats, const std::string& dotted) {
  const nlohmann::json* node = &stats;
  std::string part;
  for (std::istringstream parts(dotted); std::getline(parts, part, '.');) node = &(*node)[part];
  return node->get<std::uint64_t>();
}

nlohmann::json stats_of(const std::filesystem::path& folder) {
  return nlohmann::json::parse(test::read_text(folder / "stats.json"))["stats"];
}

class Sequences : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto built =
        test::run_blursim("trace build " + kSource + "/traces/scenes/tests/sequence.yaml -o '" +
                          trace_.string() + "'");
    ASSERT_EQ(built.exit_code, 0) << built.err;
  }
  test::CommandResult run(const std::filesystem::path& trace, const std::filesystem::path& out,
                          const std::string& sets = "") const {
    return test::run_blursim("run " + kSource + "/configs/quick.yaml -q --set scene='" +
                             trace.string() + "' --set frame.spp=0 " + sets + " --out '" +
                             out.string() + "'");
  }
  const test::TempDir dir_;
  const std::filesystem::path trace_ = dir_ / "sequence.trace";
};

TEST_F(Sequences, EachFrameRunsAsIfAloneAndTheRowsSumToTheTotals) {
  const auto r = run(trace_, dir_ / "all", "--set output.heatmap=true");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = frame_rows(dir_ / "all" / "frames.csv");
  const traces::Trace trace = traces::read_trace(trace_);
  ASSERT_EQ(trace.frames.size(), 4u);
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(rows[k].at("frame"), k);
    traces::Trace alone = trace;
    alone.frames = {trace.frames[k]};
    const auto file = dir_ / ("frame" + std::to_string(k) + ".trace");
    traces::write_trace(alone, file);
    const auto out = dir_ / ("alone" + std::to_string(k));
    const auto one = run(file, out, "--set output.heatmap=true");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const auto single = frame_rows(out / "frames.csv");
    ASSERT_EQ(single.size(), 1u);
    for (const auto& [name, count] : rows[k])
      if (name != "frame") {
        EXPECT_EQ(count, single[0].at(name)) << name;
      }
    const std::string suffix = k == 0 ? "" : "_" + std::to_string(k);
    for (const char* stem : {"image", "shading_heatmap"})
      EXPECT_TRUE(test::read_text(dir_ / "all" / (stem + suffix + ".exr")) ==
                  test::read_text(out / (std::string(stem) + ".exr")))
          << stem;
  }
  // The camera strafes and the torus moves: no frame is another's.
  EXPECT_FALSE(test::read_text(dir_ / "all" / "image.exr") ==
               test::read_text(dir_ / "all" / "image_3.exr"));
  const nlohmann::json stats = stats_of(dir_ / "all");
  for (const auto& [name, count] : rows[0]) {
    if (name == "frame") continue;
    std::uint64_t sum = 0;
    for (const auto& row : rows) sum += row.at(name);
    EXPECT_EQ(sum, total(stats, name)) << name;
  }
  EXPECT_EQ(total(stats, "frame.count"), 4u);
}

TEST_F(Sequences, CycleModeCountsEachFramesCycles) {
  const auto r = run(trace_, dir_ / "cycle", "--set timing.mode=cycle");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = frame_rows(dir_ / "cycle" / "frames.csv");
  ASSERT_EQ(rows.size(), 4u);
  std::uint64_t cycles = 0;
  for (const auto& row : rows) {
    EXPECT_GT(row.at("cycles"), 0u);
    cycles += row.at("cycles");
  }
  EXPECT_EQ(cycles, total(stats_of(dir_ / "cycle"), "cycles.total"));
}

// With LRU the old frame's entries are always the least recent, so they go first and a frame
// hits exactly as with empty caches; only the evictions of carried entries are added.
TEST_F(Sequences, CarriedCachesKeepTheirEntriesWhichNoLaterQuadHits) {
  const std::string small = "--set cache.capacity_quads=64 ";
  ASSERT_EQ(run(trace_, dir_ / "flush", small).exit_code, 0);
  const auto r = run(trace_, dir_ / "carry", small + "--set cache.across_frames=carry");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flush = frame_rows(dir_ / "flush" / "frames.csv");
  const auto carry = frame_rows(dir_ / "carry" / "frames.csv");
  ASSERT_EQ(flush.size(), carry.size());
  for (std::size_t k = 0; k < flush.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(carry[k].at("cache.hits"), flush[k].at("cache.hits"));
    EXPECT_EQ(carry[k].at("cache.misses"), flush[k].at("cache.misses"));
    if (k == 0) {
      EXPECT_EQ(carry[k].at("cache.evictions"), flush[k].at("cache.evictions"));
    } else {  // the cache is full from the first frame on, so every miss evicts
      EXPECT_EQ(carry[k].at("cache.evictions"), carry[k].at("cache.misses"));
    }
  }
  EXPECT_EQ(test::read_text(dir_ / "carry" / "image_3.exr"),
            test::read_text(dir_ / "flush" / "image_3.exr"));
}

TEST(SequenceScenes, OneFrameIsTheSceneWithoutTheKeys) {
  const test::TempDir dir;
  const std::string scene = kSource + "/traces/scenes/tests/motion_only.yaml";
  for (const std::string sets : {"", "--set frames=1 --set frame_rate=30"}) {
    const auto r = test::run_blursim("trace build " + scene + " " + sets + " -o '" +
                                     (dir / (sets.empty() ? "plain" : "one")).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_TRUE(test::read_text(dir / "one") == test::read_text(dir / "plain"));
}

}  // namespace
}  // namespace blursim::pipeline
