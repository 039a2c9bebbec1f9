#include "sim/campaign/suite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "tests/sim/campaign/campaign_fixture.h"

namespace vantage::sim {
namespace {

using testing::CampaignDirTest;
using ::testing::HasSubstr;

class SuiteTest : public CampaignDirTest {
 protected:
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const std::filesystem::path path = root_ / (name + ".yaml");
    std::ofstream(path) << text;
    return path;
  }
  std::string Error(const std::filesystem::path& path) {
    try {
      LoadSuite(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }
};

TEST_F(SuiteTest, TheProjectSuitesLoad) {
  EXPECT_EQ(SuiteNames(), (std::vector<std::string>{"heavy", "occluded", "paper", "visible"}));
  const Suite occluded = FindSuite("occluded");
  EXPECT_EQ(occluded.name, "occluded");
  EXPECT_GE(occluded.version, 1);
  EXPECT_EQ(occluded.seeds.first, 0);
  EXPECT_EQ(occluded.seeds.last, 199);
  ASSERT_TRUE(occluded.visible);
  EXPECT_DOUBLE_EQ(occluded.visible->lo, 0.2);
  EXPECT_DOUBLE_EQ(occluded.visible->hi, 0.7);
  EXPECT_TRUE(occluded.graspable);
  EXPECT_EQ(occluded.policies, (std::vector<std::string>{"greedy", "bfs"}));
  const Suite visible = FindSuite("visible");
  ASSERT_TRUE(visible.visible);
  EXPECT_DOUBLE_EQ(visible.visible->lo, 0.9);
  EXPECT_TRUE(visible.graspable);
  const Suite heavy = FindSuite("heavy");
  ASSERT_TRUE(heavy.visible);
  EXPECT_DOUBLE_EQ(heavy.visible->lo, 0.05);
  EXPECT_DOUBLE_EQ(heavy.visible->hi, 0.3);
  const Suite paper = FindSuite("paper");
  ASSERT_EQ(paper.scenes.size(), 4U);
  EXPECT_EQ(paper.scenes[2].filename(), "paper_scene_3.yaml");
  EXPECT_TRUE(paper.scenes[2].is_absolute());
  EXPECT_EQ(paper.seeds.first, 0);
  EXPECT_EQ(paper.seeds.last, 3);
}

TEST_F(SuiteTest, ASuiteBecomesItsCampaign) {
  const Suite occluded = FindSuite("occluded");
  const CampaignSpec spec = SuiteCampaign(occluded);
  EXPECT_EQ(spec.suite, "occluded");
  EXPECT_EQ(spec.suite_version, occluded.version);
  EXPECT_EQ(spec.seeds.last, 199);
  ASSERT_TRUE(spec.visible);
  EXPECT_TRUE(spec.graspable);
  EXPECT_TRUE(spec.scenes.empty());
  // campaign.json keeps the suite; a campaign of another version differs by --suite.
  const CampaignSpec back = CampaignSpec::FromJson(spec.ToJson(), "test");
  EXPECT_EQ(back.suite, "occluded");
  EXPECT_EQ(back.suite_version, occluded.version);
  EXPECT_EQ(back.FirstDifference(spec), "");
  CampaignSpec newer = spec;
  ++newer.suite_version;
  EXPECT_THAT(newer.FirstDifference(spec), HasSubstr("--suite: occluded version"));
  CampaignSpec plain = spec;
  plain.suite.clear();
  plain.suite_version = 0;
  EXPECT_THAT(plain.FirstDifference(spec), HasSubstr("--suite: (none) vs occluded"));

  // Scene files: seed i is scene i, run with --scene.
  const CampaignSpec paper = SuiteCampaign(FindSuite("paper"));
  ASSERT_EQ(paper.scenes.size(), 4U);
  const std::vector<WorkItem> items = PlanItems(paper);
  ASSERT_EQ(items.size(), 8U);
  EXPECT_EQ(items[2].seed, 1);
  EXPECT_EQ(items[2].scene, paper.scenes[1]);
  RunnerOptions options;
  options.out_dir = root_;
  options.episode_command = {"episode"};
  CampaignSpec with_db = paper;
  with_db.db = "/data/objects";
  const std::vector<std::string> argv = EpisodeArgv(with_db, options, items[2]);
  EXPECT_EQ(argv[1], "--scene");
  EXPECT_EQ(argv[2], paper.scenes[1]);
  EXPECT_EQ(std::count(argv.begin(), argv.end(), "--seed"), 0);
  EXPECT_EQ(std::count(argv.begin(), argv.end(), "--objects"), 0);
  const auto db = std::find(argv.begin(), argv.end(), "--db");
  ASSERT_NE(db, argv.end());
  EXPECT_EQ(*(db + 1), "/data/objects");
  CampaignSpec out_of_range = paper;
  out_of_range.seeds = {0, 4};
  try {
    PlanItems(out_of_range);
    FAIL() << "seed 4 of 4 scenes was planned";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("4 is not a scene of the 4 scene files"));
  }
}

TEST_F(SuiteTest, BadSuiteFilesAreRefusedNamingTheLineAndField) {
  const std::string good =
      "suite: NAME\nversion: 1\nseeds: 0..9\nobjects: 4..6\nvisible: 0.2..0.7\n"
      "policies: [greedy, bfs]\n";
  auto with_name = [&](const std::string& name, std::string text) {
    for (std::size_t at; (at = text.find("NAME")) != std::string::npos;) {
      text.replace(at, 4, name);
    }
    return Write(name, text);
  };
  EXPECT_EQ(LoadSuite(with_name("good", good)).seeds.last, 9);
  EXPECT_THAT(Error(with_name("unknown", good + "colour: red\n")),
              HasSubstr("unknown.yaml:7: colour: unknown key"));
  EXPECT_THAT(Error(Write("renamed",
                          "suite: other\nversion: 1\nseeds: 0..1\nobjects: 1..2\n"
                          "policies: [greedy]\n")),
              HasSubstr("renamed.yaml:1: suite: 'other' must equal the file's stem 'renamed'"));
  EXPECT_THAT(Error(with_name("noversion",
                              "suite: noversion\nseeds: 0..1\nobjects: 1..2\n"
                              "policies: [greedy]\n")),
              HasSubstr("version: missing"));
  EXPECT_THAT(Error(with_name("zero",
                              "suite: zero\nversion: 0\nseeds: 0..1\nobjects: 2..3\n"
                              "policies: [greedy]\n")),
              HasSubstr("zero.yaml:2: version: must be an integer ≥ 1"));
  EXPECT_THAT(Error(with_name("policy",
                              "suite: policy\nversion: 1\nseeds: 0..1\nobjects: 2..3\n"
                              "policies: [greedy, oracle]\n")),
              HasSubstr("policies: unknown policy 'oracle'"));
  EXPECT_THAT(Error(with_name("seeds",
                              "suite: seeds\nversion: 1\nseeds: 9..1\nobjects: 2..3\n"
                              "policies: [greedy]\n")),
              HasSubstr("seeds.yaml:3: seeds: '9..1' is empty"));
  // A band no scene can meet: one object cannot be occluded; a band of width 0.01.
  EXPECT_THAT(Error(with_name("alone",
                              "suite: alone\nversion: 1\nseeds: 0..1\nobjects: 1..3\n"
                              "visible: 0.2..0.7\npolicies: [greedy]\n")),
              HasSubstr("alone.yaml:5: visible: with 1 object nothing can hide the target"));
  EXPECT_THAT(Error(with_name("narrow",
                              "suite: narrow\nversion: 1\nseeds: 0..1\nobjects: 3..4\n"
                              "visible: 0.5..0.51\npolicies: [greedy]\n")),
              HasSubstr("is narrower than 0.05"));
  // Scene files: they must load, and exclude seeds.
  EXPECT_THAT(Error(with_name("missing",
                              "suite: missing\nversion: 1\npolicies: [greedy]\n"
                              "scenes: [nowhere.yaml]\n")),
              HasSubstr("missing.yaml:4: scenes:"));
  EXPECT_THAT(Error(with_name("both",
                              "suite: both\nversion: 1\npolicies: [greedy]\n"
                              "seeds: 0..3\nscenes: [nowhere.yaml]\n")),
              HasSubstr("both.yaml:4: seeds: a suite of scene files takes no seeds"));
  EXPECT_THAT(Error(Write("broken", "suite: [unclosed\n")), HasSubstr("broken.yaml:"));
  EXPECT_THAT(Error(root_ / "absent.yaml"), HasSubstr("suite file not found"));
  try {
    FindSuite("no_such_suite");
    FAIL() << "an unknown suite loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no suite named 'no_such_suite'"));
    EXPECT_THAT(e.what(), HasSubstr("known: heavy, occluded, paper, visible"));
  }
}

}  // namespace
}  // namespace vantage::sim
