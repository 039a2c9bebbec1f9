#include "sim/episode/episode.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner/objects/object_database.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "tests/test_support.h"

namespace vantage::sim {
namespace {

struct Resources {
  planner::ObjectDatabase database =
      planner::ObjectDatabase::Load(planner::DefaultObjectDatabaseDir());
  Pr2Model pr2 = Pr2Model::LoadDefault();
  ObjectCatalog catalog = ObjectCatalog::FromDatabase(database);
  PreparationCache preparations;
};

Resources& Shared() {
  static Resources r;
  return r;
}

EpisodeOptions Options(const std::string& policy) {
  EpisodeOptions o;
  o.scene_name = "paper_scene_4";
  o.policy = policy;
  o.catalog = &Shared().catalog;
  o.preparations = &Shared().preparations;
  return o;
}

Scene PaperScene() { return LoadScene(testing::SourceDir() / "assets/scenes/paper_scene_4.yaml"); }

nlohmann::ordered_json WithoutTimings(nlohmann::ordered_json j) {
  j.erase("timings");
  return j;
}

// RunEpisode is Episode's stages run through: the same record, and the file it writes is it.
TEST(Episode, StepByStepEqualsRunEpisode) {
  const std::filesystem::path dir = ::testing::TempDir() + "/episode_test_run";
  EpisodeOptions options = Options("bfs");
  options.out_dir = dir;
  const EpisodeSummary summary =
      RunEpisode(PaperScene(), options, Shared().database, Shared().pr2, nullptr);
  const auto written = nlohmann::ordered_json::parse(std::ifstream(summary.episode_json));

  EpisodeOptions quiet = Options("bfs");  // no out_dir: nothing is written
  Episode episode(PaperScene(), quiet, Shared().database, Shared().pr2);
  EXPECT_THROW(episode.Step(), std::logic_error);
  episode.Reset();
  int steps = 0;
  while (!episode.Done()) {
    EXPECT_FALSE(episode.candidates().empty());
    EXPECT_FALSE(episode.gains_computed());
    EXPECT_FALSE(episode.latest_scan().p_W.empty());
    EXPECT_THROW(episode.Result(), std::logic_error);
    ASSERT_TRUE(episode.Step());
    ++steps;
  }
  EXPECT_THROW(episode.Step(), std::logic_error);
  const EpisodeSummary& result = episode.Result();
  EXPECT_TRUE(result.episode_json.empty());
  EXPECT_EQ(result.outcome, summary.outcome);
  EXPECT_EQ(result.observations, steps + 1);
  EXPECT_EQ(WithoutTimings(episode.record()).dump(), WithoutTimings(written).dump());
  EXPECT_EQ(&episode.Result(), &result);  // scored once
}

// An external policy that chooses the views greedy chose gets greedy's episode: the same
// record apart from the policy's reasons.
TEST(Episode, ChosenViewsReproduceThePolicysEpisode) {
  Episode reference(PaperScene(), Options("greedy"), Shared().database, Shared().pr2);
  reference.Reset();
  while (!reference.Done()) reference.Step();
  reference.Result();
  const nlohmann::ordered_json& expected = reference.record();
  ASSERT_GE(expected["steps"].size(), 2u);

  Episode episode(PaperScene(), Options("greedy"), Shared().database, Shared().pr2);
  episode.Reset();
  EXPECT_THROW(episode.Step(planner::ViewPose{123.0, 9.0}), std::invalid_argument);
  for (size_t k = 0; !episode.Done(); ++k) {
    ASSERT_LT(k, expected["steps"].size());
    const auto& to = expected["steps"][k]["move"]["to"];
    EXPECT_TRUE(episode.gains_computed());
    ASSERT_TRUE(episode.Step(planner::ViewPose{to["base_angle_rad"], to["torso_m"]}, "mine"));
  }
  episode.Result();
  nlohmann::ordered_json got = WithoutTimings(episode.record());
  nlohmann::ordered_json want = WithoutTimings(expected);
  for (size_t k = 0; k + 1 < got["steps"].size(); ++k) {
    EXPECT_EQ(got["steps"][k]["policy_reason"], "mine");
    got["steps"][k]["policy_reason"] = want["steps"][k]["policy_reason"];
  }
  EXPECT_EQ(got.dump(), want.dump());
}

// A policy made by the caller is used and recorded by its name.
TEST(Episode, CallersPolicyFactory) {
  EpisodeOptions options = Options("no-such-policy");
  options.make_policy = [] { return planner::MakeNamedPolicy("bfs"); };
  options.max_observations = 1;  // one scan: the record is complete at once
  Episode episode(PaperScene(), options, Shared().database, Shared().pr2);
  episode.Reset();
  ASSERT_TRUE(episode.Done());
  EXPECT_EQ(episode.Result().outcome, Outcome::kBudgetExhausted);
  EXPECT_EQ(episode.record()["inputs"]["policy"], "bfs");
  EXPECT_EQ(episode.record()["result"]["outcome"], "budget_exhausted");
  EXPECT_THROW(Episode(PaperScene(), Options("no-such-policy"), Shared().database, Shared().pr2),
               std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
