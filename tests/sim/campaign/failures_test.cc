#include "sim/campaign/failures.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/campaign/campaign.h"
#include "sim/campaign/process.h"
#include "tests/sim/campaign/campaign_fixture.h"

namespace vantage::sim {
namespace {

ResultLine Line(long long seed, const std::string& policy, const std::string& result,
                const std::string& kind) {
  ResultLine r;
  r.seed = seed;
  r.policy = policy;
  r.result = result;
  r.reason_kind = kind;
  r.reason = result == "success" ? "" : kind + ": why";
  return r;
}

std::vector<std::string> Keys(const std::vector<ResultLine>& lines) {
  std::vector<std::string> keys;
  for (const ResultLine& r : lines) keys.push_back(std::to_string(r.seed) + "/" + r.policy);
  return keys;
}

TEST(PickFailures, TakesOneOfEachKindInTurnMostFrequentFirst) {
  const std::vector<ResultLine> results{
      Line(9, "greedy", "budget_exhausted", "budget_exhausted"),
      Line(1, "greedy", "budget_exhausted", "budget_exhausted"),
      Line(5, "bfs", "budget_exhausted", "budget_exhausted"),
      Line(2, "bfs", "gave_up", "no_feasible_grasp"),
      Line(7, "greedy", "gave_up", "no_feasible_grasp"),
      Line(3, "greedy", "wrong_class", "wrong_class"),
      Line(0, "greedy", "error", "signal_11"),  // no picture in a crash: never picked
      Line(4, "bfs", "timeout", "timeout"),
      Line(6, "greedy", "success", ""),
  };
  EXPECT_EQ(Keys(PickFailures(results, 2)), (std::vector<std::string>{"1/greedy", "2/bfs"}));
  EXPECT_EQ(Keys(PickFailures(results, 4)),
            (std::vector<std::string>{"1/greedy", "2/bfs", "3/greedy", "5/bfs"}));
  EXPECT_EQ(PickFailures(results, 100).size(), 6U);
  EXPECT_TRUE(PickFailures(results, 0).empty());
  EXPECT_TRUE(PickFailures({Line(6, "greedy", "success", "")}, 3).empty());
}

class FailuresTest : public testing::CampaignDirTest {
 protected:
  // A finished campaign of the stand-in episode (seeds ≡ 3 mod 4 give up, the rest succeed).
  std::filesystem::path Campaign(const std::string& name) {
    RunnerOptions options;
    options.out_dir = root_ / name;
    options.episode_command = {FAKE_EPISODE};
    options.jobs = 2;
    RunCampaign(testing::TwoPolicySpec(0, 7), options);
    return options.out_dir;
  }
  static FailureSnapshotOptions Snapshots(int n) {
    FailureSnapshotOptions o;
    o.max_episodes = n;
    o.episode_command = {FAKE_EPISODE};
    o.episode_timeout_s = 30.0;
    return o;
  }
  static nlohmann::json Index(const std::filesystem::path& dir) {
    return nlohmann::json::parse(ReadTextFile(dir / "failures" / "index.json"));
  }
};

bool IsPng(const std::filesystem::path& path) {
  const std::string bytes = ReadTextFile(path);
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST_F(FailuresTest, ReRunsFailuresWithSnapshotsAndListsTheirPictures) {
  const std::filesystem::path dir = Campaign("c");
  // No campaign episode wrote a picture.
  EXPECT_FALSE(std::filesystem::exists(dir / "episodes" / "seed-3-bfs" / "step_0.png"));
  const std::vector<FailureSnapshot> shots = SnapshotFailures(dir, Snapshots(3));
  // The stand-in's failures: seeds 3 and 7, both policies, one kind; the first three in order.
  ASSERT_EQ(shots.size(), 3U);
  EXPECT_EQ(shots[0].dir, "failures/seed-3-bfs");
  EXPECT_EQ(shots[1].dir, "failures/seed-3-greedy");
  EXPECT_EQ(shots[2].dir, "failures/seed-7-bfs");
  for (const FailureSnapshot& s : shots) {
    EXPECT_TRUE(s.reproduced) << s.dir << ": " << s.note;
    EXPECT_TRUE(s.note.empty()) << s.note;
    // One picture per observation (the stand-in's BFS takes 2 more than greedy).
    EXPECT_EQ(static_cast<int>(s.images.size()), s.recorded.observations) << s.dir;
    for (const std::string& image : s.images) EXPECT_TRUE(IsPng(dir / image)) << image;
  }
  EXPECT_EQ(shots[0].images.front(), "failures/seed-3-bfs/step_0.png");
  const nlohmann::json index = Index(dir);
  ASSERT_EQ(index["episodes"].size(), 3U);
  EXPECT_EQ(index["episodes"][0]["seed"], 3);
  EXPECT_EQ(index["episodes"][0]["policy"], "bfs");
  EXPECT_EQ(index["episodes"][0]["kind"], "gave_up/no action has positive gain");
  EXPECT_EQ(index["episodes"][0]["images"].size(), shots[0].images.size());
  EXPECT_EQ(index["episodes"][0]["reproduced"], true);
  // The campaign's own results are untouched.
  EXPECT_EQ(ReadResults(dir / "results.jsonl").size(), 16U);

  // A second report keeps what still reproduces (no re-run) and drops what is no longer picked.
  const auto written = std::filesystem::last_write_time(dir / "failures/seed-3-bfs/episode.json");
  const std::vector<FailureSnapshot> again = SnapshotFailures(dir, Snapshots(1));
  ASSERT_EQ(again.size(), 1U);
  EXPECT_TRUE(again[0].reproduced);
  EXPECT_EQ(std::filesystem::last_write_time(dir / "failures/seed-3-bfs/episode.json"), written);
  EXPECT_FALSE(std::filesystem::exists(dir / "failures/seed-3-greedy"));
  EXPECT_FALSE(std::filesystem::exists(dir / "failures/seed-7-bfs"));
  EXPECT_EQ(Index(dir)["episodes"].size(), 1U);
}

TEST_F(FailuresTest, SaysSoWhenTheReRunDiffersOrFails) {
  const std::filesystem::path dir = Campaign("c");
  // Pretend the campaign recorded another observation count for seed 3 bfs (another build).
  std::string text;
  for (ResultLine r : ReadResults(dir / "results.jsonl")) {
    if (r.seed == 3 && r.policy == "bfs") r.observations = 9;
    text += r.ToJsonLine() + "\n";
  }
  std::ofstream(dir / "results.jsonl") << text;
  FailureSnapshotOptions o = Snapshots(2);
  std::vector<FailureSnapshot> shots = SnapshotFailures(dir, o);
  ASSERT_EQ(shots.size(), 2U);
  EXPECT_FALSE(shots[0].reproduced);
  EXPECT_NE(shots[0].note.find("the re-run (this build) gave gave_up"), std::string::npos)
      << shots[0].note;
  EXPECT_NE(shots[0].note.find("observations 3"), std::string::npos) << shots[0].note;
  EXPECT_FALSE(shots[0].images.empty());  // its pictures are still shown
  EXPECT_TRUE(shots[1].reproduced);
  // A worker that cannot run: listed with the reason, no pictures, nothing thrown.
  o.episode_command = {(root_ / "missing-program").string()};
  std::filesystem::remove_all(dir / "failures");
  shots = SnapshotFailures(dir, o);
  ASSERT_EQ(shots.size(), 2U);
  EXPECT_NE(shots[1].note.find("exited with status 127"), std::string::npos) << shots[1].note;
  EXPECT_TRUE(shots[1].images.empty());
  EXPECT_EQ(Index(dir)["episodes"][1]["note"], shots[1].note);
}

TEST_F(FailuresTest, RefusesADirectoryThatIsNoCampaign) {
  EXPECT_THROW(SnapshotFailures(root_, Snapshots(1)), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
