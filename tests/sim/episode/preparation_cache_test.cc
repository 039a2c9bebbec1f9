#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "planner/objects/object_database.h"
#include "planner/perception/params.h"
#include "sim/episode/episode.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "tests/test_support.h"

namespace vantage::sim {
namespace {

const planner::ObjectDatabase& Database() {
  static const planner::ObjectDatabase db =
      planner::ObjectDatabase::Load(planner::DefaultObjectDatabaseDir());
  return db;
}

// One entry per database and parameters; the thread count is not part of the key.
TEST(PreparationCache, KeysOnDatabaseAndParametersButNotThreads) {
  PreparationCache cache;
  planner::PerceptionParams one;
  one.threads = 1;
  planner::PerceptionParams two = one;
  two.threads = 2;
  const planner::PreparedDatabase& a = cache.Get(Database(), one);
  const planner::PreparedDatabase& b = cache.Get(Database(), two);
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(cache.size(), 1u);
  ASSERT_EQ(a.models.size(), Database().classes().size());

  planner::PerceptionParams other = one;
  other.symmetric_poses = 4;
  other.registration_voxel_m *= 1.5;
  const planner::PreparedDatabase& c = cache.Get(Database(), other);
  EXPECT_NE(&a, &c);
  EXPECT_EQ(cache.size(), 2u);
  // What the cache holds is what a fresh preparation gives.
  const planner::PreparedDatabase fresh = planner::PrepareDatabase(Database(), other);
  ASSERT_EQ(fresh.models.size(), c.models.size());
  for (size_t m = 0; m < fresh.models.size(); ++m) {
    ASSERT_EQ(fresh.models[m].poses.size(), c.models[m].poses.size());
    for (size_t p = 0; p < fresh.models[m].poses.size(); ++p) {
      EXPECT_EQ(fresh.models[m].poses[p].feature_p_P, c.models[m].poses[p].feature_p_P);
    }
  }
}

// Start prepares in the background; Get (from several threads at once) waits for that one
// preparation instead of starting another, and it equals a fresh one.
TEST(PreparationCache, StartRunsInTheBackgroundAndGetWaitsForIt) {
  PreparationCache cache;
  planner::PerceptionParams params;
  params.threads = 2;
  cache.Start(Database(), params);
  cache.Start(Database(), params);  // under way already: nothing more
  EXPECT_EQ(cache.size(), 1u);
  const planner::PreparedDatabase* seen[3] = {nullptr, nullptr, nullptr};
  std::vector<std::thread> askers;
  for (int t = 0; t < 3; ++t) {
    askers.emplace_back([&, t] { seen[t] = &cache.Get(Database(), params); });
  }
  for (auto& a : askers) a.join();
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_EQ(seen[1], seen[2]);
  EXPECT_EQ(cache.size(), 1u);
  const planner::PreparedDatabase fresh = planner::PrepareDatabase(Database(), params);
  ASSERT_EQ(fresh.models.size(), seen[0]->models.size());
  for (size_t m = 0; m < fresh.models.size(); ++m) {
    EXPECT_EQ(fresh.models[m].features.size(), seen[0]->models[m].features.size());
    for (size_t p = 0; p < fresh.models[m].poses.size(); ++p) {
      EXPECT_EQ(fresh.models[m].poses[p].feature_p_P, seen[0]->models[m].poses[p].feature_p_P);
      EXPECT_EQ(fresh.models[m].poses[p].sorted_height, seen[0]->models[m].poses[p].sorted_height);
    }
  }
  // Get without Start prepares on the caller's thread.
  PreparationCache lazy;
  EXPECT_EQ(lazy.Get(Database(), params).models.size(), fresh.models.size());
}

nlohmann::json WithoutTimings(const std::filesystem::path& file) {
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in);
  j.erase("timings");
  return j;
}

// An episode that reuses a warmed cache and catalog writes the same episode.json (apart from
// wall times) as one that prepares everything itself.
TEST(PreparationCache, SharedResourcesDoNotChangeTheEpisode) {
  const Pr2Model pr2 = Pr2Model::LoadDefault();
  const Scene scene = LoadScene(testing::SourceDir() / "assets/scenes/paper_scene_4.yaml");
  const std::filesystem::path dir = ::testing::TempDir() + "/preparation_cache_test";
  EpisodeOptions alone;
  alone.scene_name = "paper_scene_4";
  alone.out_dir = dir / "alone";
  const EpisodeSummary a = RunEpisode(scene, alone, Database(), pr2, nullptr);

  PreparationCache cache;
  const ObjectCatalog catalog = ObjectCatalog::FromDatabase(Database());
  EpisodeOptions shared = alone;
  shared.out_dir = dir / "shared";
  shared.preparations = &cache;
  shared.catalog = &catalog;
  cache.Get(Database(), EpisodePerceptionParams(shared));
  const EpisodeSummary b = RunEpisode(scene, shared, Database(), pr2, nullptr);
  EXPECT_EQ(cache.size(), 1u);  // the episode found the warmed entry
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(WithoutTimings(a.episode_json), WithoutTimings(b.episode_json));
}

}  // namespace
}  // namespace vantage::sim
