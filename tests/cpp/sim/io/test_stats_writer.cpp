#include <gmock/gmock.h>

#include <nlohmann/json.hpp>

#include "sim/io/stats_writer.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::io {
namespace {

using ::testing::HasSubstr;

struct Fixture {
  stats::Registry registry;
  Provenance provenance;
  Fixture() {
    registry.counter("cache.hits", "lookups", "hits").add(12);
    registry.counter("cache.misses", "lookups", "misses").add(3);
    registry.value("cache.hit_rate", "1", "rate").set(0.8);
    auto& d = registry.distribution("aas.spacing_par", "px", "spacing");
    d.sample(1.0);
    d.sample(3.0);
    registry.histogram("aas.spacing_perp", "px", "spacing", 1.0, 3.0, 2).sample(1.5);
    registry.value("image.psnr", "dB", "infinite for identical images")
        .set(std::numeric_limits<double>::infinity());
    provenance = current_provenance("00112233aabbccdd", 7);
    provenance.wall_seconds = 1.25;
  }
};

TEST(StatsJson, NestsByDottedNameWithProvenance) {
  Fixture f;
  const auto j = stats_json(f.registry, f.provenance);
  EXPECT_EQ(j["stats"]["cache"]["hits"], 12);
  EXPECT_EQ(j["stats"]["cache"]["misses"], 3);
  EXPECT_DOUBLE_EQ(j["stats"]["cache"]["hit_rate"].get<double>(), 0.8);
  EXPECT_EQ(j["stats"]["aas"]["spacing_par"]["count"], 2);
  EXPECT_DOUBLE_EQ(j["stats"]["aas"]["spacing_par"]["mean"].get<double>(), 2.0);
  EXPECT_EQ(j["stats"]["aas"]["spacing_perp"]["buckets"], nlohmann::ordered_json::array({1, 0}));
  EXPECT_TRUE(j["stats"]["image"]["psnr"].is_null());  // JSON has no infinity
  EXPECT_EQ(j["provenance"]["config_hash"], "00112233aabbccdd");
  EXPECT_EQ(j["provenance"]["seed"], 7);
  EXPECT_FALSE(j["provenance"]["git_revision"].get<std::string>().empty());
  EXPECT_FALSE(j["provenance"]["blursim_version"].get<std::string>().empty());
  EXPECT_GT(j["provenance"]["peak_rss_bytes"].get<std::uint64_t>(), 0u);
}

TEST(StatsCsv, OneFlatRowWithDottedColumns) {
  Fixture f;
  test::TempDir dir;
  write_stats_csv(dir / "stats.csv", f.registry, f.provenance);
  const std::string text = test::read_text(dir / "stats.csv");
  const auto nl = text.find('\n');
  ASSERT_NE(nl, std::string::npos);
  const std::string header = text.substr(0, nl);
  const std::string row = text.substr(nl + 1);
  EXPECT_THAT(header, HasSubstr("cache.hits,cache.misses,cache.hit_rate,aas.spacing_par.count"));
  EXPECT_THAT(header, HasSubstr("provenance.config_hash"));
  EXPECT_THAT(row, HasSubstr(",12,3,0.8,2,"));
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  EXPECT_EQ(row.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(StatsJson, WrittenFileParsesAndLeavesNoTemporary) {
  Fixture f;
  test::TempDir dir;
  write_stats_json(dir / "stats.json", f.registry, f.provenance);
  const auto j = nlohmann::json::parse(test::read_text(dir / "stats.json"));
  EXPECT_EQ(j["stats"]["cache"]["hits"], 12);
  EXPECT_FALSE(std::filesystem::exists(dir / "stats.json.tmp"));
}

TEST(StatsJson, SameStatisticsGiveTheSameBytesApartFromVolatileProvenance) {
  Fixture a, b;
  b.provenance.started_utc = "other";
  b.provenance.wall_seconds = 99.0;
  auto ja = stats_json(a.registry, a.provenance);
  auto jb = stats_json(b.registry, b.provenance);
  for (const char* field : kVolatileProvenanceFields) {
    ja["provenance"].erase(field);
    jb["provenance"].erase(field);
  }
  EXPECT_EQ(ja.dump(), jb.dump());
}

}  // namespace
}  // namespace blursim::io
