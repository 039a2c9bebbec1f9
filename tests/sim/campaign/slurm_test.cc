#include "sim/campaign/slurm.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/sim/campaign/campaign_fixture.h"

namespace vantage::sim {
namespace {

CampaignSpec Spec(long long first, long long last) { return testing::TwoPolicySpec(first, last); }

class SlurmTest : public testing::CampaignDirTest {
 protected:
  SlurmOptions Options(int tasks) const {
    SlurmOptions o;
    o.out_dir = root_ / "c";
    o.campaign_command = {"/opt/it's here/vantage", "campaign"};
    o.array_tasks = tasks;
    return o;
  }
};

// Runs `bash -c SCRIPT ARGS...` and returns its stdout.
std::string Bash(const std::string& script, const std::vector<std::string>& args) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("vantage_slurm_bash_" + std::to_string(::getpid()));
  std::ostringstream command;
  command << "bash -c " << ShellQuote(script) << " bash";
  for (const std::string& a : args) command << ' ' << ShellQuote(a);
  command << " > " << out.string();
  EXPECT_EQ(std::system(command.str().c_str()), 0) << command.str();
  std::ifstream in(out);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(out);
  return text;
}

TEST(ShellQuote, SurvivesBashUnchanged) {
  for (const std::string text : {"plain", "with space", "it's", "$HOME `id` \"q\" \\ *", ""}) {
    EXPECT_EQ(Bash("printf %s \"$1\"", {text}), text) << ShellQuote(text);
  }
}

TEST(SbatchQuote, EscapesWhatSbatchWouldSplitOrTakeForAComment) {
  EXPECT_EQ(SbatchQuote("/c/with space/task-%a.log"), "\"/c/with space/task-%a.log\"");
  EXPECT_EQ(SbatchQuote("a\"b\\c#d"), "\"a\\\"b\\\\c\\#d\"");
}

TEST_F(SlurmTest, ARefusedOptionWritesNothing) {
  for (const auto& [partition, arg] : std::vector<std::pair<std::string, std::string>>{
           {"", "time=1"}, {"a b", ""}, {"", "--x\ny"}}) {
    SlurmOptions o = Options(2);
    o.partition = partition;
    if (!arg.empty()) o.sbatch_args = {arg};
    EXPECT_THROW(PrepareSlurmCampaign(Spec(0, 3), o), std::runtime_error) << partition << arg;
    EXPECT_FALSE(std::filesystem::exists(root_ / "c" / "campaign.json")) << partition << arg;
  }
  // A submission sbatch refuses: undone, so the corrected command finds a fresh directory.
  SlurmOptions o = Options(2);
  const SlurmPlan plan = PrepareSlurmCampaign(Spec(0, 3), o);
  EXPECT_TRUE(plan.fresh);
  ASSERT_TRUE(std::filesystem::exists(root_ / "c" / "campaign.json"));
  UndoSlurmPreparation(o);
  EXPECT_FALSE(std::filesystem::exists(root_ / "c"));
  EXPECT_TRUE(PrepareSlurmCampaign(Spec(0, 3), o).fresh);
}

TEST(DefaultArrayTasks, OnePerTwentyFiveSeeds) {
  EXPECT_EQ(DefaultArrayTasks(Spec(0, 0)), 1);
  EXPECT_EQ(DefaultArrayTasks(Spec(0, 24)), 1);
  EXPECT_EQ(DefaultArrayTasks(Spec(0, 25)), 2);
  EXPECT_EQ(DefaultArrayTasks(Spec(0, 999)), 40);
}

TEST_F(SlurmTest, ScriptRunsEachShardOfTheArray) {
  CampaignSpec spec = Spec(0, 9);
  spec.visible = RealRange{0.2, 0.6};
  spec.episode_args = {"--ablate", "no priors"};
  SlurmOptions o = Options(4);
  o.partition = "short";
  o.sbatch_args = {"--time=01:00:00"};
  const std::string script = SlurmArrayScript(spec, o, {0, 1, 2, 5, 7, 8});
  EXPECT_NE(script.find("#SBATCH --array=0-2,5,7-8\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_EQ(script.find("--cpus-per-task"), std::string::npos);  // Slurm's default
  // Replace exec by printing the argv, one a line, to see what task 2 would run.
  std::string probe = script;
  probe.replace(probe.find("\nexec "), 6, "\nprintf '%s\\n' ");
  const std::string task2 =
      Bash("export SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=3\n" + probe, {});
  const std::string out = (std::filesystem::absolute(o.out_dir) / "shards").string();
  EXPECT_EQ(task2,
            "/opt/it's here/vantage\ncampaign\n--seeds\n0..9\n--policies\ngreedy,bfs\n"
            "--objects\n4..10\n--visible\n0.2..0.6\n--episode-timeout\n600\n--progress-every\n"
            "60\n--jobs\n3\n--shard\n2/4\n--resume\n--out\n" +
                out + "/shard-2\n--episode-arg=--ablate\n--episode-arg=no priors\n");
}

TEST_F(SlurmTest, ScriptRefusesOptionsSbatchCannotTake) {
  SlurmOptions o = Options(2);
  o.sbatch_args = {"time=1"};
  EXPECT_THROW(SlurmArrayScript(Spec(0, 3), o, {0, 1}), std::runtime_error);
  o.sbatch_args = {"--comment=a\nb"};
  EXPECT_THROW(SlurmArrayScript(Spec(0, 3), o, {0, 1}), std::runtime_error);
  o.sbatch_args.clear();
  o.partition = "a b";
  EXPECT_THROW(SlurmArrayScript(Spec(0, 3), o, {0, 1}), std::runtime_error);
}

TEST_F(SlurmTest, PrepareChecksTheDirectoryAndTracksShards) {
  SlurmOptions o = Options(0);
  const SlurmPlan plan = PrepareSlurmCampaign(Spec(0, 59), o);
  EXPECT_EQ(plan.array_tasks, 3);  // the default for 60 seeds
  EXPECT_EQ(plan.indices, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(std::filesystem::exists(o.out_dir / "campaign.json"));
  EXPECT_TRUE(std::filesystem::exists(plan.script));
  // Again without --resume: refused; with --resume and other options: refused, named.
  SlurmOptions again = Options(0);
  EXPECT_THROW(PrepareSlurmCampaign(Spec(0, 59), again), std::runtime_error);
  again.resume = true;
  try {
    PrepareSlurmCampaign(Spec(0, 58), again);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--seeds: 0..58 vs 0..59"), std::string::npos) << e.what();
  }
  // Shard 1 complete (as if its task had run): only 0 and 2 are left, and merging refuses.
  const CampaignSpec shard1 = [] {
    CampaignSpec s = Spec(0, 59);
    s.shard_index = 1;
    s.shard_count = 3;
    return s;
  }();
  const std::filesystem::path dir = SlurmShardDir(o.out_dir, 1);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "campaign.json") << shard1.ToJson();
  std::ofstream results(dir / "results.jsonl");
  for (const WorkItem& item : PlanItems(shard1)) {
    ResultLine r;
    r.seed = item.seed;
    r.policy = item.policy;
    r.result = "success";
    results << r.ToJsonLine() << "\n";
  }
  results.close();
  SlurmOptions resume = Options(0);
  resume.resume = true;
  const SlurmPlan rest = PrepareSlurmCampaign(Spec(0, 59), resume);
  EXPECT_EQ(rest.array_tasks, 3);
  EXPECT_EQ(rest.indices, (std::vector<int>{0, 2}));
  const std::vector<ShardStatus> status = SlurmShardStatus(Spec(0, 59), resume);
  ASSERT_EQ(status.size(), 3U);
  EXPECT_EQ(status[1].done, 40);
  EXPECT_EQ(status[0].done, 0);
  try {
    MergeSlurmShards(Spec(0, 59), resume);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("array task 0: 0 of 40 episodes"), std::string::npos)
        << e.what();
  }
}

// A task count past an int in slurm/array.json (2^32 + 3 wrapped to 3, the true count) is
// refused naming the file and field, not resumed.
TEST_F(SlurmTest, ResumeRefusesATaskCountPastAnInt) {
  SlurmOptions o = Options(0);
  PrepareSlurmCampaign(Spec(0, 59), o);
  const std::filesystem::path array_json = o.out_dir / "slurm" / "array.json";
  std::ifstream in(array_json);
  nlohmann::json a = nlohmann::json::parse(in);
  in.close();
  ASSERT_EQ(a.at("array_tasks").get<int>(), 3);
  a["array_tasks"] = 4294967299LL;
  std::ofstream(array_json) << a.dump(2) << "\n";
  SlurmOptions resume = Options(0);
  resume.resume = true;
  try {
    const SlurmPlan plan = PrepareSlurmCampaign(Spec(0, 59), resume);
    ADD_FAILURE() << "resumed with " << plan.array_tasks << " tasks";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), array_json.string() +
                                         ": field 'array_tasks': 4294967299 is not an integer in "
                                         "[1, 10000000]");
  }
}

TEST_F(SlurmTest, PrepareRefusesMoreTasksThanSeedsAndShardedSpecs) {
  SlurmOptions o = Options(5);
  EXPECT_THROW(PrepareSlurmCampaign(Spec(0, 3), o), std::runtime_error);
  CampaignSpec sharded = Spec(0, 9);
  sharded.shard_count = 2;
  SlurmOptions o2 = Options(2);
  EXPECT_THROW(PrepareSlurmCampaign(sharded, o2), std::runtime_error);
}

}  // namespace
}  // namespace vantage::sim
