// The `blursim` command as users run it: exit codes, --help, info and config check.
#include <gmock/gmock.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "sim/config/run_config.hpp"
#include "tests/cpp/support/command.hpp"

namespace blursim::test {
namespace {

using ::testing::HasSubstr;

TEST(Cli, HelpOnEverySubcommandExitsZero) {
  for (const char* args :
       {"--help", "info --help", "version --help", "config --help", "config check --help"}) {
    const auto r = run_blursim(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_THAT(r.out, HasSubstr("Usage")) << args;
  }
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_blursim("").exit_code, 2);
  EXPECT_EQ(run_blursim("no-such-command").exit_code, 2);
  EXPECT_EQ(run_blursim("info --no-such-flag").exit_code, 2);
  EXPECT_EQ(run_blursim("config check").exit_code, 2);
}

// run --image-compression: how image.exr is stored, never what it holds; a value it does not
// know is a usage error.
TEST(Cli, ImageCompressionChangesTheFileNotThePixels) {
  const TempDir dir;
  const std::string run =
      std::string("run ") + BLURSIM_SOURCE_DIR + "/configs/quick.yaml -q --out '";
  ASSERT_EQ(run_blursim(run + (dir / "zip").string() + "'").exit_code, 0);
  const auto none = run_blursim(run + (dir / "none").string() + "' --image-compression none");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_GT(std::filesystem::file_size(dir / "none" / "image.exr"),
            std::filesystem::file_size(dir / "zip" / "image.exr"));
  const auto same = run_blursim("image compare '" + (dir / "none" / "image.exr").string() + "' '" +
                                (dir / "zip" / "image.exr").string() + "' --json");
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(nlohmann::json::parse(same.out)["rmse"], 0.0) << same.out;
  const auto bad = run_blursim(run + (dir / "bad").string() + "' --image-compression lzma");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--image-compression"));
}

TEST(Cli, VersionNamesTheRevision) {
  const auto r = run_blursim("version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("blursim "));
  EXPECT_THAT(r.out, HasSubstr("(git "));
}

TEST(Cli, InfoJsonListsEveryKeyAndStatistic) {
  const auto r = run_blursim("info --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& keys = j.at("config_keys");
  EXPECT_EQ(keys.size(), config::run_schema().describe().size());
  bool found = false;
  for (const auto& k : keys) {
    for (const char* field : {"path", "type", "default", "range", "allowed", "unit", "doc"})
      EXPECT_TRUE(k.contains(field)) << field;
    if (k["path"] == "cache.capacity_quads") {
      found = true;
      EXPECT_EQ(k["type"], "integer");
      EXPECT_EQ(k["default"], "1024");
      EXPECT_EQ(k["range"], "[1, 1048576]");
      EXPECT_EQ(k["unit"], "quads");
    }
  }
  EXPECT_TRUE(found);
  ASSERT_FALSE(j.at("statistics").empty());
  for (const auto& s : j["statistics"])
    for (const char* field : {"name", "kind", "unit", "description"})
      EXPECT_FALSE(s.at(field).get<std::string>().empty()) << field;
}

TEST(Cli, InfoTextShowsTheSameKeys) {
  const auto r = run_blursim("info");
  ASSERT_EQ(r.exit_code, 0);
  for (const auto& k : config::run_schema().key_paths()) EXPECT_THAT(r.out, HasSubstr(k));
  EXPECT_THAT(r.out, HasSubstr("sim.wall_seconds"));
}

class CliConfig : public ::testing::Test {
 protected:
  void SetUp() override { write_text(dir_ / "scene.yaml", "# stand-in\n"); }
  std::string file(const std::string& name, const std::string& text) {
    write_text(dir_ / name, text);
    return "'" + (dir_ / name).string() + "'";
  }
  TempDir dir_;
};

TEST_F(CliConfig, CheckPrintsTheResolvedConfig) {
  const auto r = run_blursim("config check " +
                             file("c.yaml", "scene: scene.yaml\ncache: {capacity_quads: 64}\n") +
                             " --set cache.policy=fifo");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("capacity_quads: 64"));
  EXPECT_THAT(r.out, HasSubstr("policy: fifo"));
  EXPECT_THAT(r.out, HasSubstr("t_ref: 0.5"));  // defaults filled in
}

TEST_F(CliConfig, CheckJsonGivesResolvedTreeYamlAndHash) {
  const auto r = run_blursim("config check --json " + file("c.yaml", "scene: scene.yaml\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["resolved"]["cache"]["capacity_quads"], 1024);
  EXPECT_THAT(j["yaml"].get<std::string>(), HasSubstr("capacity_quads: 1024"));
  EXPECT_EQ(j["hash"].get<std::string>().size(), 16u);
}

TEST_F(CliConfig, ResolvedOutputChecksAgainToTheSameText) {
  const auto first =
      run_blursim("config check --json " + file("c.yaml", "scene: scene.yaml\nseed: 99\n"));
  const std::string yaml = nlohmann::json::parse(first.out)["yaml"];
  const auto second = run_blursim("config check --json " + file("r.yaml", yaml));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(nlohmann::json::parse(second.out)["yaml"], yaml);
}

TEST_F(CliConfig, ConfigErrorsExitTwoWithLocation) {
  struct Case {
    const char* text;
    const char* expect;
  };
  for (const Case& c :
       {Case{"scene: scene.yaml\ncache: {capacity_qads: 64}\n",
             "c.yaml:2:9: key `cache.capacity_qads`: unknown key; did you mean "
             "`cache.capacity_quads`?"},
        Case{"scene: scene.yaml\ncache: {ways: x}\n", "c.yaml:2:15: key `cache.ways`"},
        Case{"scene: scene.yaml\nframe: {spp: 100}\n", "found `100`"},
        Case{"scene: [unclosed\n", "YAML syntax error"}}) {
    const auto r = run_blursim("config check " + file("c.yaml", c.text));
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_THAT(r.err, HasSubstr(c.expect)) << c.text;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST_F(CliConfig, MissingConfigFileExitsTwoNamingIt) {
  const auto r = run_blursim("config check /nonexistent/blursim.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/blursim.yaml"));
}

TEST_F(CliConfig, BadSetExitsTwo) {
  const auto r = run_blursim("config check " + file("c.yaml", "scene: scene.yaml\n") +
                             " --set cache.capacity_quads=-4");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--set cache.capacity_quads=-4"));
}

TEST(CliBundledConfigs, EveryBundledConfigChecks) {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(BLURSIM_SOURCE_DIR) / "configs")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().parent_path().filename() == "sweeps" ||
        entry.path().parent_path().filename() == "studies")
      continue;  // sweep files have their own schema (the analysis package checks them)
    const auto r = run_blursim("config check '" + entry.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace blursim::test
