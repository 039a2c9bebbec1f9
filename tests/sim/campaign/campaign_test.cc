#include "sim/campaign/campaign.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <thread>

namespace vantage::sim {
namespace {

CampaignSpec Spec(long long first, long long last) {
  CampaignSpec spec;
  spec.seeds = {first, last};
  spec.policies = {"greedy", "bfs"};
  spec.objects = {4, 10};
  return spec;
}

class CampaignTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("vantage_campaign_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  RunnerOptions Options(const std::string& name, int jobs = 2) const {
    RunnerOptions options;
    options.out_dir = root_ / name;
    options.episode_command = {FAKE_EPISODE};
    options.jobs = jobs;
    options.episode_timeout_s = 30.0;
    return options;
  }
  // (seed/policy) → result line, checking that no key appears twice.
  static std::map<std::string, ResultLine> ByKey(const std::filesystem::path& dir) {
    std::map<std::string, ResultLine> out;
    for (const ResultLine& r : ReadResults(dir / "results.jsonl")) {
      const std::string key = std::to_string(r.seed) + "/" + r.policy;
      EXPECT_EQ(out.count(key), 0U) << key << " appears twice";
      out[key] = r;
    }
    return out;
  }
  static void ExpectSameResults(const std::map<std::string, ResultLine>& a,
                                const std::map<std::string, ResultLine>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [key, r] : a) {
      ASSERT_EQ(b.count(key), 1U) << key;
      EXPECT_TRUE(r.SameResult(b.at(key)))
          << key << ": " << r.ToJsonLine() << " vs " << b.at(key).ToJsonLine();
    }
  }
  std::filesystem::path root_;
};

TEST(ParseRanges, AcceptsRangesAndRejectsMalformedOnes) {
  EXPECT_EQ(ParseIntRange("3..7", "--seeds").size(), 5);
  EXPECT_EQ(ParseIntRange("9", "--seeds").first, 9);
  EXPECT_THROW(ParseIntRange("7..3", "--seeds"), std::runtime_error);
  EXPECT_THROW(ParseIntRange("a..b", "--seeds"), std::runtime_error);
  EXPECT_THROW(ParseIntRange("1..", "--seeds"), std::runtime_error);
  EXPECT_THROW(ParseIntRange("1..2x", "--seeds"), std::runtime_error);
  EXPECT_DOUBLE_EQ(ParseRealRange("0.2..0.6", "--visible").hi, 0.6);
  EXPECT_THROW(ParseRealRange("0.6", "--visible"), std::runtime_error);
  EXPECT_EQ(ParseShard("1/4"), std::make_pair(1, 4));
  EXPECT_THROW(ParseShard("4/4"), std::runtime_error);
  EXPECT_THROW(ParseShard("x"), std::runtime_error);
}

TEST(PlanItems, ShardsPartitionTheItemsAndKeepPairsTogether) {
  const CampaignSpec all = Spec(0, 9);
  EXPECT_EQ(PlanItems(all).size(), 20U);
  CampaignSpec s0 = all, s1 = all;
  s0.shard_count = s1.shard_count = 2;
  s1.shard_index = 1;
  const auto a = PlanItems(s0), b = PlanItems(s1);
  EXPECT_EQ(a.size() + b.size(), 20U);
  for (const WorkItem& item : a) EXPECT_EQ(item.seed % 2, 0);
  for (const WorkItem& item : PlanItems(all)) {
    EXPECT_GE(item.objects, 4);
    EXPECT_LE(item.objects, 10);
  }
  // The object count is a function of the seed alone.
  EXPECT_EQ(PlanItems(all)[0].objects, PlanItems(all)[1].objects);
}

TEST_F(CampaignTest, RunsEveryItemOnceAndSummarises) {
  const RunnerOptions options = Options("full");
  const CampaignReport report = RunCampaign(Spec(0, 9), options);
  EXPECT_EQ(report.planned, 20);
  EXPECT_EQ(report.ran, 20);
  const auto results = ByKey(options.out_dir);
  EXPECT_EQ(results.size(), 20U);
  EXPECT_EQ(results.at("3/greedy").result, "gave_up");
  EXPECT_EQ(results.at("4/bfs").result, "success");
  EXPECT_TRUE(std::filesystem::exists(options.out_dir / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(options.out_dir / "summary.md"));
}

TEST_F(CampaignTest, CrashAndHangAreRecordedAndTheCampaignFinishes) {
  CampaignSpec spec = Spec(0, 5);
  spec.episode_args = {"--crash-seed", "2", "--hang-seed", "4", "--fail-seed", "5"};
  RunnerOptions options = Options("faults");
  options.episode_timeout_s = 1.0;
  RunCampaign(spec, options);
  const auto results = ByKey(options.out_dir);
  ASSERT_EQ(results.size(), 12U);
  EXPECT_EQ(results.at("2/greedy").result, "error");
  EXPECT_NE(results.at("2/greedy").reason.find("signal 6"), std::string::npos)
      << results.at("2/greedy").reason;
  EXPECT_EQ(results.at("4/bfs").result, "timeout");
  EXPECT_EQ(results.at("5/greedy").result, "error");
  EXPECT_NE(results.at("5/greedy").reason.find("did not settle"), std::string::npos);
  EXPECT_EQ(results.at("1/greedy").result, "success");
}

TEST_F(CampaignTest, KilledCampaignResumesToTheUninterruptedResult) {
  CampaignSpec spec = Spec(0, 11);
  spec.episode_args = {"--sleep-ms", "150"};
  const RunnerOptions reference = Options("reference");
  RunCampaign(spec, reference);

  const RunnerOptions options = Options("killed");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      RunCampaign(spec, options);
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  // Kill it mid-way: some lines are written, some episodes are in flight.
  for (int i = 0; i < 200; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (ReadResults(options.out_dir / "results.jsonl").size() >= 6) break;
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::size_t before = ReadResults(options.out_dir / "results.jsonl").size();
  EXPECT_GE(before, 6U);
  EXPECT_LT(before, 24U) << "the campaign finished before it could be killed";
  // Leave a torn line, as a kill in the middle of a write would.
  std::ofstream(options.out_dir / "results.jsonl", std::ios::app) << R"({"seed":11,"pol)";

  RunnerOptions resume = options;
  resume.resume = true;
  const CampaignReport report = RunCampaign(spec, resume);
  EXPECT_EQ(report.skipped, static_cast<int>(before));
  ExpectSameResults(ByKey(options.out_dir), ByKey(reference.out_dir));
}

TEST_F(CampaignTest, ResumeRefusesOtherOptionsAndNamesThem) {
  const RunnerOptions options = Options("resume");
  RunCampaign(Spec(0, 1), options);
  RunnerOptions resume = options;
  resume.resume = true;
  CampaignSpec other = Spec(0, 1);
  other.policies = {"greedy", "random"};
  try {
    RunCampaign(other, resume);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--policies"), std::string::npos) << e.what();
  }
  // Without --resume an existing campaign directory is refused too.
  EXPECT_THROW(RunCampaign(Spec(0, 1), options), std::runtime_error);
}

TEST_F(CampaignTest, ShardsMergeToTheUnshardedRun) {
  const RunnerOptions whole = Options("whole");
  RunCampaign(Spec(0, 7), whole);
  std::vector<std::filesystem::path> dirs;
  for (int i = 0; i < 2; ++i) {
    CampaignSpec spec = Spec(0, 7);
    spec.shard_index = i;
    spec.shard_count = 2;
    const RunnerOptions shard = Options("shard" + std::to_string(i), 1);
    RunCampaign(spec, shard);
    dirs.push_back(shard.out_dir);
  }
  EXPECT_EQ(MergeCampaigns(dirs, root_ / "merged"), 16);
  ExpectSameResults(ByKey(root_ / "merged"), ByKey(whole.out_dir));
  EXPECT_TRUE(std::filesystem::exists(root_ / "merged" / "summary.json"));
}

TEST_F(CampaignTest, UnwritableDirectoryIsAnError) {
  RunnerOptions options = Options("x");
  options.out_dir = "/proc/vantage-no-such-dir";
  EXPECT_THROW(RunCampaign(Spec(0, 1), options), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
