// Campaign state that must never be trusted blindly: results.jsonl lines checked by --resume and
// merge (refused or repaired, never silently), environmental failures redone, SIGINT/SIGTERM
// stopping a run with its summary and run record, campaign.json values checked.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "sim/campaign/campaign.h"
#include "tests/sim/campaign/campaign_fixture.h"

namespace vantage::sim {
namespace {

CampaignSpec Spec(long long first, long long last) { return testing::TwoPolicySpec(first, last); }

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::filesystem::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void WriteLines(const std::filesystem::path& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  for (const std::string& line : lines) out << line << "\n";
}

// An injected fault for the stand-in worker, set while the object lives (fake_episode.cc).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { ::unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
};

class CampaignStateTest : public testing::CampaignDirTest {
 protected:
  RunnerOptions Options(const std::string& name, int jobs = 2) const {
    RunnerOptions options;
    options.out_dir = root_ / name;
    options.episode_command = {FAKE_EPISODE};
    options.jobs = jobs;
    options.episode_timeout_s = 30.0;
    return options;
  }
  static RunnerOptions Resume(RunnerOptions options, bool repair = false) {
    options.resume = true;
    options.repair = repair;
    return options;
  }
  // (seed/policy) → result, each key once.
  static std::map<std::string, ResultLine> ByKey(const std::filesystem::path& dir) {
    std::map<std::string, ResultLine> out;
    for (const ResultLine& r : ReadResults(dir / "results.jsonl")) {
      const std::string key = std::to_string(r.seed) + "/" + r.policy;
      EXPECT_EQ(out.count(key), 0U) << key << " appears twice";
      out[key] = r;
    }
    return out;
  }
  static void ExpectSameResults(const std::filesystem::path& a, const std::filesystem::path& b) {
    const auto ra = ByKey(a), rb = ByKey(b);
    ASSERT_EQ(ra.size(), rb.size());
    for (const auto& [key, r] : ra) {
      ASSERT_EQ(rb.count(key), 1U) << key;
      EXPECT_TRUE(r.SameResult(rb.at(key))) << key << ": " << r.ToJsonLine();
    }
  }
  static std::string ErrorOf(const std::function<void()>& run) {
    try {
      run();
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "(no error)";
  }
};

TEST(ResultLineSchema, RefusesWhatNoRunnerWrites) {
  EXPECT_NO_THROW(ResultLine::FromJson(R"({"seed":1,"policy":"greedy","result":"success"})"));
  for (const char* line : {R"({"seed":1,"policy":"greedy","result":"won"})",
                           R"({"seed":"1","policy":"greedy","result":"success"})",
                           R"({"seed":1.5,"policy":"greedy","result":"success"})",
                           R"({"seed":1,"policy":"","result":"success"})",
                           R"({"seed":1,"policy":"greedy","result":"success","observations":-2})",
                           R"([1,2,3])", "garbage", "\x01\x02\xff\xfe"}) {
    EXPECT_THROW(ResultLine::FromJson(line), std::runtime_error) << line;
  }
  try {
    ResultLine::FromJson(std::string("{\"seed\x00\x01", 8));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("binary data, not JSON", 0), 0U) << e.what();
  }
}

// Integers past an int (or past int64, read as unsigned) were wrapped by nlohmann's get<int>():
// observations 5000000000 read as 705032704, a seed of 2^64 − 1 as −1. Each is refused naming
// its field and the range.
TEST(ResultLineSchema, HugeIntegersAreRefusedNotWrapped) {
  const std::string head = R"({"policy":"greedy","result":"success",)";
  for (const auto& [field, text] : std::vector<std::pair<std::string, std::string>>{
           {"observations", R"("seed":1,"observations":5000000000)"},
           {"observations", R"("seed":1,"observations":1e300)"},
           {"objects", R"("seed":1,"objects":4294967296)"},
           {"scene_draws", R"("seed":1,"scene_draws":2147483648)"},
           {"scene_start_views", R"("seed":1,"scene_start_views":-3)"},
           {"seed", R"("seed":18446744073709551615)"},
           {"seed", R"("seed":9223372036854775808)"},
           {"seed", R"("seed":-1)"}}) {
    const std::string line = head + text + "}";
    try {
      const ResultLine r = ResultLine::FromJson(line);
      ADD_FAILURE() << line << " read as " << r.ToJsonLine();
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("field '" + field + "': ", 0), 0U) << e.what();
      EXPECT_NE(std::string(e.what()).find("is not an integer in [0, "), std::string::npos)
          << e.what();
    }
  }
  const ResultLine most = ResultLine::FromJson(
      head + R"("seed":9223372036854775807,"observations":2147483647,"scene_draws":0})");
  EXPECT_EQ(most.seed, 9223372036854775807LL);
  EXPECT_EQ(most.observations, 2147483647);
  EXPECT_EQ(most.scene_draws, 0);
}

// The same in an episode.json a worker left: totals.observations past an int is refused.
TEST_F(CampaignStateTest, EpisodeResultRefusesHugeIntegers) {
  const std::filesystem::path dir = root_;
  WorkItem item;
  item.seed = 1;
  item.policy = "greedy";
  for (
      const auto& [field, json] : std::vector<std::pair<std::string, std::string>>{
          {"totals.observations",
           R"({"result":{"outcome":"success"},"totals":{"observations":4294967297,"cost":{"total":1}}})"},
          {"inputs.objects",
           R"({"result":{"outcome":"success"},"totals":{"observations":1,"cost":{"total":1}},"inputs":{"objects":4294967300}})"},
          {"scene_generation.draws",
           R"({"result":{"outcome":"success"},"totals":{"observations":1,"cost":{"total":1}},"scene_generation":{"draws":2.5e10}})"}}) {
    WriteLines(dir / "episode.json", {json});
    try {
      const ResultLine r = ReadEpisodeResult(dir, item);
      ADD_FAILURE() << json << " read as " << r.ToJsonLine();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("field '" + field + "': "), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("is not an integer in [0, 2147483647]"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(WorkerFailureKindTest, SpellingsRoundTripAndOthersAreNotTheRunners) {
  using Kind = WorkerFailureKind::Kind;
  const std::vector<std::pair<WorkerFailureKind, std::string>> kinds = {
      {{Kind::kTimeout, 0}, "timeout"},
      {{Kind::kSignal, 11}, "signal_11"},
      {{Kind::kSignal, 9}, "signal_9"},
      {{Kind::kExitStatus, 1}, "exit_status_1"},
      {{Kind::kExitStatus, 255}, "exit_status_255"},
      {{Kind::kUnreadableResult, 0}, "unreadable_result"}};
  for (const auto& [kind, text] : kinds) {
    EXPECT_EQ(ToString(kind), text);
    EXPECT_EQ(ParseWorkerFailureKind(text), kind) << text;
  }
  // An episode's own kinds, derived ones and near misses are not the runner's.
  for (const char* text : {"no_feasible_grasp", "budget_exhausted", "rotation", "Timeout",
                           "signal_", "signal_x", "signal_011", "signal_1234", "signal_15 ",
                           "exit_status_-1", "exit_status_", "The move to (θ #, h #) failed"}) {
    EXPECT_EQ(ParseWorkerFailureKind(text), std::nullopt) << text;
  }
}

TEST(ResultLineSchema, EnvironmentalMarkRoundTripsAndOldLinesAreRecognised) {
  ResultLine r;
  r.seed = 3;
  r.policy = "bfs";
  r.result = "error";
  r.reason = "worker killed by signal 15 (Terminated)";
  r.reason_kind = "signal_15";
  EXPECT_EQ(r.ToJsonLine().find("environmental"), std::string::npos);  // written only when set
  EXPECT_TRUE(NeedsRedo(r));  // a line from before the mark: by its signal
  r.reason_kind = "signal_11";
  r.reason = "worker killed by signal 11 (Segmentation fault)";
  EXPECT_FALSE(NeedsRedo(r));  // a crash is a result
  r.reason = "worker exited with status 1: vantage: error: cannot write x: No space left on device";
  r.reason_kind = "exit_status_1";
  EXPECT_TRUE(NeedsRedo(r));  // an old disk-full line
  r.reason = "worker exited with status 1: vantage: error: scene did not settle";
  EXPECT_FALSE(NeedsRedo(r));
  r.environmental = true;
  const ResultLine back = ResultLine::FromJson(r.ToJsonLine());
  EXPECT_TRUE(back.environmental);
  EXPECT_TRUE(NeedsRedo(back));
}

TEST_F(CampaignStateTest, AuditSortsEveryLineWithItsNumber) {
  const RunnerOptions options = Options("audit", 1);  // lines in plan order
  CampaignSpec spec = Spec(0, 3);
  RunCampaign(spec, options);
  const std::filesystem::path path = options.out_dir / "results.jsonl";
  std::vector<std::string> lines = Lines(path);
  ASSERT_EQ(lines.size(), 8U);
  ResultLine other_result = ResultLine::FromJson(lines[2]);
  other_result.cost += 1.0;
  ResultLine outside = ResultLine::FromJson(lines[0]);
  outside.seed = 57;
  ResultLine foreign = ResultLine::FromJson(lines[0]);
  foreign.policy = "random";
  ResultLine disk_full = ResultLine::FromJson(lines[4]);
  disk_full.result = "error";
  disk_full.reason = "worker exited with status 75: vantage: error: No space left on device";
  disk_full.environmental = true;
  lines[4] = disk_full.ToJsonLine();
  lines.insert(lines.begin() + 1, "this is not json");                          // line 2
  lines.insert(lines.begin() + 3, std::string("\x7f\x45\x4c\x46\x02\x01", 6));  // line 4
  lines.push_back(lines[0]);                                                    // line 11: a repeat
  lines.push_back(other_result.ToJsonLine());  // line 12: disagrees
  lines.push_back(outside.ToJsonLine());       // line 13
  lines.push_back(foreign.ToJsonLine());       // line 14
  WriteLines(path, lines);
  std::ofstream(path, std::ios::app) << R"({"seed":3,"pol)";  // line 15, torn

  const ResultsAudit audit = AuditResults(spec, path);
  std::map<int, std::string> refused;
  for (const BadResultLine& b : audit.refused) refused[b.line] = b.reason;
  ASSERT_EQ(refused.size(), 7U);
  EXPECT_EQ(refused[2].rfind("not JSON", 0), 0U) << refused[2];
  EXPECT_EQ(refused[4].rfind("binary data, not JSON", 0), 0U) << refused[4];
  EXPECT_EQ(refused[11], "repeats line 1 (seed 0 greedy)");
  // The copies of seed 1 greedy (line 5 and 12) disagree: both are refused, the redo decides.
  EXPECT_EQ(refused[5], "seed 1 greedy has another result on line 12");
  EXPECT_EQ(refused[12], "seed 1 greedy has another result on line 5");
  EXPECT_EQ(refused[13], "seed 57 is outside the campaign's seeds 0..3");
  EXPECT_EQ(refused[14], "policy 'random' is not one of the campaign's (greedy,bfs)");
  ASSERT_EQ(audit.redo.size(), 1U);
  EXPECT_EQ(audit.redo[0].line, 7);
  EXPECT_EQ(audit.torn_line, 15);
  EXPECT_EQ(audit.done.size(), 6U);
  // In another shard's plan a seed of the campaign is refused as not this shard's.
  spec.shard_count = 2;
  spec.shard_index = 1;
  const ResultsAudit shard = AuditResults(spec, path);
  bool named = false;
  for (const BadResultLine& b : shard.refused)
    named = named || b.reason == "seed 0 is not in shard 1/2";
  EXPECT_TRUE(named);
  EXPECT_EQ(
      DescribeRefusedLines(path, audit.refused),
      path.string() + ": line 2: " + refused[2] + " (and 6 more bad lines: 4, 5, 11, 12, 13, 14)");
}

TEST_F(CampaignStateTest, ResumeRefusesBadLinesNamingThemAndChangesNothing) {
  const RunnerOptions reference = Options("reference");
  RunCampaign(Spec(0, 5), reference);
  const RunnerOptions options = Options("garbage");
  RunCampaign(Spec(0, 5), options);
  const std::filesystem::path path = options.out_dir / "results.jsonl";
  std::vector<std::string> lines = Lines(path);
  lines.insert(lines.begin() + 4, "{\"seed\": 2, \"policy\": \"greedy\"");  // line 5
  lines.resize(9);                                                          // some episodes to do
  WriteLines(path, lines);
  const std::string before = Read(path);
  const std::string message = ErrorOf([&] { RunCampaign(Spec(0, 5), Resume(options)); });
  EXPECT_NE(message.find(path.string() + ": line 5: not JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("--repair"), std::string::npos) << message;
  EXPECT_EQ(Read(path), before);
  EXPECT_FALSE(std::filesystem::exists(options.out_dir / "results.rejected.jsonl"));

  // --repair: the line goes to results.rejected.jsonl with its number, the rest is run.
  const CampaignReport report = RunCampaign(Spec(0, 5), Resume(options, /*repair=*/true));
  EXPECT_EQ(report.skipped, 8);
  EXPECT_EQ(report.ran, 4);
  const std::vector<std::string> rejected = Lines(options.out_dir / "results.rejected.jsonl");
  ASSERT_EQ(rejected.size(), 1U);
  const nlohmann::json j = nlohmann::json::parse(rejected[0]);
  EXPECT_EQ(j.at("line").get<int>(), 5);
  EXPECT_EQ(j.at("text").get<std::string>(), "{\"seed\": 2, \"policy\": \"greedy\"");
  ExpectSameResults(options.out_dir, reference.out_dir);
}

TEST_F(CampaignStateTest, RepairRedoesDisagreeingDuplicatesAndDropsForeignSeeds) {
  const RunnerOptions reference = Options("reference");
  RunCampaign(Spec(0, 3), reference);
  const RunnerOptions options = Options("dupes", 1);
  RunCampaign(Spec(0, 3), options);
  const std::filesystem::path path = options.out_dir / "results.jsonl";
  std::vector<std::string> lines = Lines(path);
  ResultLine wrong = ResultLine::FromJson(lines[1]);
  wrong.result = "wrong_pose";
  ResultLine outside = ResultLine::FromJson(lines[0]);
  outside.seed = 99;
  lines.push_back(lines[3]);  // an identical repeat
  lines.push_back(wrong.ToJsonLine());
  lines.push_back(outside.ToJsonLine());
  lines.push_back(std::string("\0\0\0\xff binary", 11));
  WriteLines(path, lines);
  EXPECT_NE(ErrorOf([&] {
              RunCampaign(Spec(0, 3), Resume(options));
            }).find(": line 2: seed 0 bfs has another result on line 10"),
            std::string::npos);
  const CampaignReport report = RunCampaign(Spec(0, 3), Resume(options, true));
  EXPECT_EQ(report.ran, 1);  // seed 0 bfs, whose copies disagreed
  EXPECT_EQ(Lines(options.out_dir / "results.rejected.jsonl").size(), 5U);
  ExpectSameResults(options.out_dir, reference.out_dir);
  EXPECT_EQ(Lines(path).size(), 8U);
}

TEST_F(CampaignStateTest, EnvironmentalFailuresAreMarkedLeftOutAndRedone) {
  const RunnerOptions reference = Options("reference");
  RunCampaign(Spec(0, 5), reference);
  const RunnerOptions options = Options("env");
  CampaignReport report;
  {
    const ScopedEnv nospace("FAKE_EPISODE_NOSPACE", "1");
    const ScopedEnv text("FAKE_EPISODE_NOSPACE_TEXT", "2");
    const ScopedEnv term("FAKE_EPISODE_SIGTERM", "4");
    report = RunCampaign(Spec(0, 5), options);
  }
  EXPECT_EQ(report.ran, 12);
  EXPECT_EQ(report.to_redo, 6);  // seeds 1, 2 and 4, both policies
  const auto results = ByKey(options.out_dir);
  for (const char* key : {"1/greedy", "2/bfs", "4/greedy"}) {
    EXPECT_TRUE(results.at(key).environmental) << key << ": " << results.at(key).ToJsonLine();
    EXPECT_EQ(results.at(key).result, "error");
  }
  EXPECT_NE(results.at("1/bfs").reason.find("status 75"), std::string::npos);
  EXPECT_NE(results.at("4/bfs").reason.find("signal 15"), std::string::npos);
  EXPECT_FALSE(results.at("0/greedy").environmental);
  // The summary leaves them out and says so.
  const nlohmann::json summary = nlohmann::json::parse(Read(options.out_dir / "summary.json"));
  EXPECT_EQ(summary.at("episodes").get<int>(), 6);
  EXPECT_EQ(summary.at("to_redo").get<int>(), 6);
  EXPECT_NE(Read(options.out_dir / "summary.md").find("6 more failed for an environmental reason"),
            std::string::npos);
  EXPECT_EQ(MissingItems(Spec(0, 5), ReadResults(options.out_dir / "results.jsonl")).size(), 6U);

  const CampaignReport resumed = RunCampaign(Spec(0, 5), Resume(options));
  EXPECT_EQ(resumed.redone, 6);
  EXPECT_EQ(resumed.ran, 6);
  EXPECT_EQ(resumed.to_redo, 0);
  ExpectSameResults(options.out_dir, reference.out_dir);
  EXPECT_EQ(Lines(options.out_dir / "results.rejected.jsonl").size(), 6U);
  EXPECT_EQ(nlohmann::json::parse(Read(options.out_dir / "summary.json")).count("to_redo"), 0U);
}

TEST_F(CampaignStateTest, AnOldDiskFullErrorLineIsRedone) {
  const RunnerOptions reference = Options("reference");
  RunCampaign(Spec(0, 3), reference);
  const RunnerOptions options = Options("old");
  RunCampaign(Spec(0, 3), options);
  const std::filesystem::path path = options.out_dir / "results.jsonl";
  std::vector<std::string> lines = Lines(path);
  // As the runner wrote it before environmental failures were marked.
  nlohmann::ordered_json old = nlohmann::ordered_json::parse(lines[5]);
  old["result"] = "error";
  old["reason"] =
      "worker exited with status 1: vantage: error: cannot write /c/episodes/seed-2-bfs/"
      "episode.json: write: No space left on device";
  old["reason_kind"] = "exit_status_1";
  lines[5] = old.dump();
  WriteLines(path, lines);
  const CampaignReport report = RunCampaign(Spec(0, 3), Resume(options));
  EXPECT_EQ(report.ran, 1);
  EXPECT_EQ(report.redone, 1);
  ExpectSameResults(options.out_dir, reference.out_dir);
}

TEST_F(CampaignStateTest, MergeRefusesBadLinesAndShardsOfDifferentSplits) {
  std::vector<std::filesystem::path> halves;
  for (int i = 0; i < 2; ++i) {
    CampaignSpec spec = Spec(0, 5);
    spec.shard_index = i;
    spec.shard_count = 2;
    const RunnerOptions shard = Options("half" + std::to_string(i), 1);
    RunCampaign(spec, shard);
    halves.push_back(shard.out_dir);
  }
  CampaignSpec third = Spec(0, 5);
  third.shard_index = 1;
  third.shard_count = 3;
  const RunnerOptions other = Options("third1");
  RunCampaign(third, other);
  std::string message = ErrorOf([&] { MergeCampaigns({halves[0], other.out_dir}, root_ / "m1"); });
  EXPECT_NE(message.find("is shard 1/3 but"), std::string::npos) << message;
  EXPECT_NE(message.find("shards of different splits do not merge"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(root_ / "m1" / "results.jsonl"));

  // A seed of the other shard inside shard 0's results: named with its line.
  const std::filesystem::path path = halves[0] / "results.jsonl";
  std::vector<std::string> lines = Lines(path);
  lines.push_back(Lines(halves[1] / "results.jsonl")[0]);
  WriteLines(path, lines);
  message = ErrorOf([&] { MergeCampaigns(halves, root_ / "m2"); });
  EXPECT_NE(message.find(path.string() + ": line 7: seed 1 is not in shard 0/2"), std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(root_ / "m2" / "results.jsonl"));
  lines.pop_back();
  // An environmental failure is not merged: the merge counts it missing.
  ResultLine env = ResultLine::FromJson(lines[0]);
  env.result = "error";
  env.reason = "worker killed by signal 9 (Killed)";
  env.reason_kind = "signal_9";
  env.environmental = true;
  lines[0] = env.ToJsonLine();
  WriteLines(path, lines);
  message = ErrorOf([&] { MergeCampaigns(halves, root_ / "m3", /*require_complete=*/true); });
  EXPECT_NE(message.find("1 of 12 (seed/policy) results are missing (0/greedy), 1 of them "
                         "environmental failures to redo"),
            std::string::npos)
      << message;
  EXPECT_EQ(MergeCampaigns(halves, root_ / "m4"), 11);
}

// Runs the campaign in a child process, sends it `signal_number` once `lines` results are
// written, and returns the child's exit status (the report's stop signal, or 100 + what went
// wrong).
int RunAndSignal(const CampaignSpec& spec, const RunnerOptions& options, int signal_number,
                 std::size_t lines) {
  const pid_t child = ::fork();
  if (child == 0) {
    try {
      ::_exit(RunCampaign(spec, options).stopped_by_signal);
    } catch (...) {
      ::_exit(101);
    }
  }
  for (int i = 0; i < 500; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (ReadResults(options.out_dir / "results.jsonl").size() >= lines) break;
  }
  ::kill(child, signal_number);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST_F(CampaignStateTest, SigintAndSigtermStopTheWorkersAndWriteTheSummaryAndRunRecord) {
  CampaignSpec spec = Spec(0, 11);
  spec.episode_args = {"--sleep-ms", "200"};
  const RunnerOptions reference = Options("reference");
  RunCampaign(spec, reference);
  for (const int signal_number : {SIGINT, SIGTERM}) {
    const RunnerOptions options = Options("stopped" + std::to_string(signal_number));
    EXPECT_EQ(RunAndSignal(spec, options, signal_number, 4), signal_number);
    const std::size_t done = ReadResults(options.out_dir / "results.jsonl").size();
    EXPECT_GE(done, 4U);
    EXPECT_LT(done, 24U);  // stopped, not run to its end
    const std::vector<RunRecord> runs = ReadRunRecords(options.out_dir);
    ASSERT_EQ(runs.size(), 1U);
    EXPECT_EQ(runs[0].ran, static_cast<int>(done));  // in-flight episodes are not counted
    const nlohmann::json summary = nlohmann::json::parse(Read(options.out_dir / "summary.json"));
    EXPECT_EQ(summary.at("episodes").get<std::size_t>(), done);
    for (const ResultLine& r : ReadResults(options.out_dir / "results.jsonl")) {
      EXPECT_NE(r.result, "error") << r.ToJsonLine();  // no stopped worker recorded as a failure
    }
    const CampaignReport resumed = RunCampaign(spec, Resume(options));
    EXPECT_EQ(resumed.ran, 24 - static_cast<int>(done));
    ExpectSameResults(options.out_dir, reference.out_dir);
  }
}

TEST(CampaignSpec, ValuesNoCommandLineGivesAreRefusedNamingTheField) {
  CampaignSpec spec = Spec(0, 3);
  nlohmann::json j = nlohmann::json::parse(spec.ToJson());
  for (const auto& [field, value] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"shard", {0, 0}},
                                                           {"shard", {2, 2}},
                                                           // 2^32 + 1 wrapped to 1: shard 0/1
                                                           {"shard", {0, 4294967297LL}},
                                                           {"seeds", {0, 18446744073709551615ULL}},
                                                           {"seeds", {0.5, 2}},
                                                           {"seeds", {5, 2}},
                                                           {"seeds", {-1, 2}},
                                                           {"objects", {0, 3}},
                                                           {"policies", nlohmann::json::array()},
                                                           {"policies", {"greedy", "greedy"}},
                                                           {"visible", {0.5, 1.5}}}) {
    nlohmann::json bad = j;
    bad[field] = value;
    try {
      CampaignSpec::FromJson(bad.dump(), "c/campaign.json");
      ADD_FAILURE() << field << " = " << value.dump() << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("c/campaign.json: field '" + field + "'", 0), 0U)
          << e.what();
    }
  }
  // A suite version past an int (2^32 + 3 read as 3).
  nlohmann::json suite = j;
  suite["suite"] = {{"name", "visible"}, {"version", 4294967299LL}, {"file", "s.yaml"}};
  try {
    const CampaignSpec read = CampaignSpec::FromJson(suite.dump(), "c/campaign.json");
    ADD_FAILURE() << "suite version read as " << read.suite_version;
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "c/campaign.json: field 'suite': 4294967299 is not an integer in [0, 2147483647]");
  }
}

}  // namespace
}  // namespace vantage::sim
