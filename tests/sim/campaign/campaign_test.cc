#include "sim/campaign/campaign.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/sim/campaign/campaign_fixture.h"

namespace vantage::sim {
namespace {

CampaignSpec Spec(long long first, long long last) { return testing::TwoPolicySpec(first, last); }

class CampaignTest : public testing::CampaignDirTest {
 protected:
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
  // Seed 2 crashed (SIGABRT), seed 4 hung past the timeout, seed 5 exited 1 with a message.
  static void ExpectFaultsRecorded(const std::map<std::string, ResultLine>& results) {
    EXPECT_EQ(results.at("2/greedy").result, "error");
    EXPECT_NE(results.at("2/greedy").reason.find("signal 6"), std::string::npos)
        << results.at("2/greedy").reason;
    EXPECT_EQ(results.at("4/bfs").result, "timeout");
    EXPECT_EQ(results.at("5/greedy").result, "error");
    EXPECT_NE(results.at("5/greedy")
                  .reason.find("status 1: vantage: error: scene of seed 5 did "
                               "not settle"),
              std::string::npos)
        << results.at("5/greedy").reason;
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
  ExpectFaultsRecorded(results);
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
  // The killed run left no run record; the resume's counts what it ran.
  const std::vector<RunRecord> runs = ReadRunRecords(options.out_dir);
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_EQ(runs[0].ran, 24 - static_cast<int>(before));
  ExpectSameResults(ByKey(options.out_dir), ByKey(reference.out_dir));
}

// A campaign killed while a worker it just forked still has the lock's descriptor (between
// fork and closing it, or orphaned and not yet ended): the directory is free as soon as the
// campaign itself has ended, not when the last such worker does.
TEST_F(CampaignTest, AKilledCampaignsForkedChildDoesNotHoldItsLock) {
  const std::filesystem::path dir = root_ / "forked";
  int ready[2], hold[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(hold), 0);
  const pid_t campaign = ::fork();
  ASSERT_GE(campaign, 0);
  if (campaign == 0) {
    ::close(hold[1]);
    const CampaignLock lock(dir);
    const pid_t worker = ::fork();
    if (worker == 0) {  // keeps every descriptor until the test closes hold[1]
      char c = 0;
      (void)!::read(hold[0], &c, 1);
      ::_exit(0);
    }
    (void)!::write(ready[1], &worker, sizeof worker);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  ::close(hold[0]);
  pid_t worker = -1;
  ASSERT_EQ(::read(ready[0], &worker, sizeof worker), static_cast<ssize_t>(sizeof worker));
  ::close(ready[0]);
  ::kill(campaign, SIGKILL);
  int status = 0;
  ::waitpid(campaign, &status, 0);
  EXPECT_EQ(::kill(worker, 0), 0) << "the worker should still be alive";
  EXPECT_NO_THROW(CampaignLock lock(dir));
  ::close(hold[1]);
  ::kill(worker, SIGKILL);
}

// A campaign that really runs is refused, named; once killed (not yet reaped: a zombie) its
// directory is free at once. Within one process a second lock on a directory is refused too,
// and leaves the first one held.
TEST_F(CampaignTest, ALiveHolderIsRefusedAndAKilledOneIsNot) {
  const std::filesystem::path dir = root_ / "held";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t campaign = ::fork();
  ASSERT_GE(campaign, 0);
  if (campaign == 0) {
    const CampaignLock lock(dir);
    (void)!::write(ready[1], "x", 1);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  try {
    CampaignLock lock(dir, std::chrono::milliseconds(100));
    ADD_FAILURE() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("held is in use by another vantage campaign (pid " +
                                         std::to_string(campaign) + ")"),
              std::string::npos)
        << e.what();
  }
  ::kill(campaign, SIGKILL);  // kill(2) returns before it has ended; the lock waits for that
  EXPECT_NO_THROW(CampaignLock lock(dir));
  int status = 0;
  ::waitpid(campaign, &status, 0);

  const CampaignLock first(dir);
  try {
    CampaignLock second(dir, std::chrono::milliseconds(0));
    ADD_FAILURE() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << e.what();
  }
  const pid_t other = ::fork();  // another process finds it held still
  ASSERT_GE(other, 0);
  if (other == 0) {
    try {
      CampaignLock lock(dir, std::chrono::milliseconds(0));
    } catch (const std::runtime_error&) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  ::waitpid(other, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << status;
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

TEST_F(CampaignTest, RunRecordsTheWorkersCpuTimeApartFromTheirWallTime) {
  // A worker that sleeps 300 ms and computes almost nothing: wall time, next to no CPU time.
  RunnerOptions options = Options("sleepy");
  CampaignSpec spec = Spec(0, 1);
  spec.episode_args = {"--sleep-ms", "300"};
  RunCampaign(spec, options);
  const std::vector<RunRecord> runs = ReadRunRecords(options.out_dir);
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_GE(runs[0].episode_wall_s, 4 * 0.3);
  EXPECT_GT(runs[0].episode_cpu_s, 0.0);
  EXPECT_LT(runs[0].episode_cpu_s, runs[0].episode_wall_s / 4);
  std::ifstream in(options.out_dir / "summary.json");
  const nlohmann::json t = nlohmann::json::parse(in).at("throughput");
  EXPECT_NEAR(t.at("mean_episode_cpu_s").get<double>(), runs[0].episode_cpu_s / 4, 1e-9);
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
  // The merged throughput: Σ episodes / Σ shard wall times, and Σ of the shards' own rates.
  double wall_s = 0.0, rates = 0.0;
  for (const std::filesystem::path& dir : dirs) {
    const std::vector<RunRecord> runs = ReadRunRecords(dir);
    ASSERT_EQ(runs.size(), 1U) << dir;
    EXPECT_EQ(runs[0].ran, 8);
    EXPECT_EQ(runs[0].jobs, 1);
    EXPECT_GT(runs[0].episode_wall_s, 0.0);
    wall_s += runs[0].wall_s;
    rates += 8 / (runs[0].wall_s / 3600.0);
  }
  std::ifstream in(root_ / "merged" / "summary.json");
  const nlohmann::json t = nlohmann::json::parse(in).at("throughput");
  EXPECT_EQ(t.at("shards").get<int>(), 2);
  EXPECT_EQ(t.at("episodes").get<int>(), 16);
  EXPECT_NEAR(t.at("episodes_per_hour").get<double>(), 16 / (wall_s / 3600.0), 1e-6);
  EXPECT_NEAR(t.at("aggregate_episodes_per_hour").get<double>(), rates, 1e-6);
  EXPECT_GT(t.at("mean_episode_wall_s").get<double>(), 0.0);
  // A merge leaves no run record of its own: merging again gives the same throughput.
  EXPECT_FALSE(std::filesystem::exists(root_ / "merged" / "runs.jsonl"));
}

// What the parent loaded before the campaign: a forked worker sees it without loading it.
std::string g_preloaded;

// A stand-in episode run in the forked worker itself (RunnerOptions::in_process): it answers from
// the argv as fake_episode.cc does, crashes on seed 2, hangs on seed 4, fails on seed 5, and
// records what it inherited (the parent's preloaded state; any open descriptor above 2).
int InProcessEpisode(const std::vector<std::string>& argv) {
  long long seed = -1;
  std::string policy, out, threads = "none";
  for (std::size_t i = 1; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--seed") seed = std::stoll(argv[i + 1]);
    if (argv[i] == "--policy") policy = argv[i + 1];
    if (argv[i] == "--out") out = argv[i + 1];
    if (argv[i] == "--threads") threads = argv[i + 1];
  }
  if (seed == 2) std::abort();
  if (seed == 4) {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  if (seed == 5) {
    std::cerr << "vantage: error: scene of seed 5 did not settle\n";
    return 1;
  }
  int open_fds = 0;
  for (int fd = 3; fd < 256; ++fd) open_fds += ::fcntl(fd, F_GETFD) != -1 ? 1 : 0;
  std::ofstream(std::filesystem::path(out) / "episode.json")
      << R"({"result": {"outcome": "success", "reason": ")" << g_preloaded << " fds=" << open_fds
      << " threads=" << threads << R"("}, "totals": {"observations": 1, "cost": {"total": )" << seed
      << "}}}\n";
  return 0;
}

TEST_F(CampaignTest, BeforeWorkersRunsOnceBeforeTheFirstWorkerAndNotWhenNothingIsLeft) {
  g_preloaded = "not yet";
  int calls = 0;
  RunnerOptions options = Options("before");
  options.in_process = InProcessEpisode;
  options.before_workers = [&calls] {
    ++calls;
    g_preloaded = "warmed";
  };
  RunCampaign(Spec(6, 7), options);
  EXPECT_EQ(calls, 1);
  const auto results = ByKey(options.out_dir);
  ASSERT_EQ(results.size(), 4U);
  // Every worker, the first included, saw what the hook loaded in the parent.
  for (const auto& [key, r] : results) {
    EXPECT_EQ(r.reason.rfind("warmed ", 0), 0U) << key << ": " << r.reason;
  }
  // A resume with nothing left to run does not call it.
  options.resume = true;
  EXPECT_EQ(RunCampaign(Spec(6, 7), options).ran, 0);
  EXPECT_EQ(calls, 1);
}

TEST_F(CampaignTest, InProcessWorkersShareWhatTheParentLoadedAndStayIsolated) {
  g_preloaded = "db-preloaded";
  RunnerOptions options = Options("in_process");
  options.in_process = InProcessEpisode;
  options.episode_timeout_s = 1.0;
  options.episode_threads = 3;
  const CampaignReport report = RunCampaign(Spec(0, 6), options);
  EXPECT_EQ(report.ran, 14);
  const auto results = ByKey(options.out_dir);
  ASSERT_EQ(results.size(), 14U);
  ExpectFaultsRecorded(results);
  // The worker saw the parent's state, none of its descriptors (lock, results file), and the
  // thread count the runner passes.
  EXPECT_EQ(results.at("6/bfs").result, "success");
  EXPECT_EQ(results.at("6/bfs").reason, "db-preloaded fds=0 threads=3");
  EXPECT_DOUBLE_EQ(results.at("6/bfs").cost, 6.0);
  // The campaign's lock was not inherited by the hung worker: the directory is free at once.
  EXPECT_NO_THROW(CampaignLock lock(options.out_dir));
}

TEST(EpisodeArgv, PassesThreadsUnlessTheEpisodeArgsSetThem) {
  CampaignSpec spec = Spec(0, 1);
  RunnerOptions options;
  options.episode_command = {"vantage", "episode"};
  options.out_dir = "/c";
  options.episode_threads = 1;
  const WorkItem item{7, "bfs", 5, ""};
  const std::vector<std::string> expected = {
      "vantage",   "episode",   "--seed", "7",     "--policy",
      "bfs",       "--objects", "5",      "--out", "/c/episodes/seed-7-bfs",
      "--threads", "1"};
  EXPECT_EQ(EpisodeArgv(spec, options, item), expected);
  spec.episode_args = {"--threads=2"};
  const std::vector<std::string> argv = EpisodeArgv(spec, options, item);
  EXPECT_EQ(std::count(argv.begin(), argv.end(), "--threads"), 0);
  EXPECT_EQ(argv.back(), "--threads=2");
  options.episode_threads = 0;
  spec.episode_args.clear();
  EXPECT_EQ(EpisodeArgv(spec, options, item).size(), 10U);
  spec.graspable = true;
  const std::vector<std::string> graspable = EpisodeArgv(spec, options, item);
  EXPECT_EQ(std::count(graspable.begin(), graspable.end(), "--graspable"), 1);
}

TEST(CampaignSpec, GraspableRoundTripsAndOlderSpecsReadWithoutIt) {
  CampaignSpec spec;
  spec.seeds = {0, 3};
  spec.policies = {"greedy"};
  const std::string old_json = spec.ToJson();
  EXPECT_EQ(old_json.find("graspable"), std::string::npos);  // unchanged for older campaigns
  EXPECT_FALSE(CampaignSpec::FromJson(old_json, "old").graspable);
  spec.graspable = true;
  const CampaignSpec back = CampaignSpec::FromJson(spec.ToJson(), "new");
  EXPECT_TRUE(back.graspable);
  CampaignSpec plain = back;
  plain.graspable = false;
  EXPECT_EQ(back.FirstDifference(plain), "--graspable: on vs off");
  EXPECT_EQ(back.FirstDifference(back), "");
}

TEST_F(CampaignTest, UnwritableDirectoryIsAnError) {
  RunnerOptions options = Options("x");
  options.out_dir = "/proc/vantage-no-such-dir";
  EXPECT_THROW(RunCampaign(Spec(0, 1), options), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
