// `vantage campaign`: many randomized episodes in worker processes (sim/campaign/campaign.h),
// locally or as a Slurm job array (sim/campaign/slurm.h), and `vantage campaign merge` to join
// shard directories.
//
// Test-only: VANTAGE_CAMPAIGN_WORKER=PROGRAM replaces `vantage episode` as the worker (the tests
// use a stand-in that is fast and can crash or hang on request).

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "planner/decision/policy.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/failures.h"
#include "sim/campaign/slurm.h"
#include "sim/world/scene.h"
#include "tools/vantage/campaign_worker.h"
#include "tools/vantage/command.h"

namespace vantage::tools {
namespace {

std::vector<std::string> SplitPolicies(const std::string& text) {
  std::vector<std::string> policies;
  std::stringstream s(text);
  std::string item;
  const std::vector<std::string> known = planner::PolicyNames();
  while (std::getline(s, item, ',')) {
    if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string names;
      for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
      throw std::runtime_error("--policies: unknown policy '" + item + "' (known: " + names + ")");
    }
    if (std::find(policies.begin(), policies.end(), item) != policies.end()) {
      throw std::runtime_error("--policies: '" + item + "' is listed twice");
    }
    policies.push_back(item);
  }
  if (policies.empty()) throw std::runtime_error("--policies: no policy given");
  return policies;
}

// Seeds in one campaign at most (the plan is held in memory).
constexpr long long kMaxSeeds = 10'000'000;

struct CampaignArgs {
  std::string seeds;
  std::string policies = "greedy,bfs";
  std::string objects = "4..10";
  std::string visible;
  bool graspable = false;
  int jobs = 0;
  int threads_per_episode = 0;
  int failure_snapshots = 0;
  double timeout_s = 600.0;
  std::string out;
  bool resume = false;
  std::string shard = "0/1";
  std::vector<std::string> episode_args;
  double progress_every_s = 10.0;
  std::string worker_mode = "fork";
  bool slurm = false;
  int array_tasks = 0;
  std::string partition;
  std::vector<std::string> slurm_args;
  bool no_submit = false;
  bool wait = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_partial = false;
};

// --slurm: writes the array script and submits it; with --wait also waits and merges.
int RunOnSlurm(const CampaignArgs& args, const sim::CampaignSpec& spec,
               const std::filesystem::path& out_dir, const std::string& worker) {
  sim::SlurmOptions o;
  o.out_dir = out_dir;
  o.campaign_command = {SelfExe(), "campaign"};
  o.worker = worker;
  if (args.array_tasks < 0) throw std::runtime_error("--array-tasks must be at least 1");
  o.array_tasks = args.array_tasks;
  o.partition = args.partition;
  o.jobs_per_task = args.jobs;
  o.episode_timeout_s = args.timeout_s;
  o.progress_every_s = args.progress_every_s;
  o.sbatch_args = args.slurm_args;
  o.resume = args.resume;
  if (!args.no_submit) {
    for (const char* program : {"sbatch", "squeue"}) {
      if (sim::FindOnPath(program).empty()) {
        throw std::runtime_error(std::string("--slurm: ") + program +
                                 " is not on PATH (install Slurm's client, e.g. Debian's "
                                 "slurm-client, or use --no-submit to write the script only)");
      }
    }
  }
  const sim::SlurmPlan plan = sim::PrepareSlurmCampaign(spec, o);
  // One submitter at a time, and never a second array over shards that are still running.
  const sim::CampaignLock lock(o.out_dir / "slurm");
  if (args.resume && !args.no_submit && !plan.indices.empty()) {
    const std::vector<std::string> active = sim::ActiveSlurmJobs(o);
    if (!active.empty()) {
      throw std::runtime_error("--resume: Slurm job " + active.front() + " of " +
                               o.out_dir.string() +
                               " is still queued or running; wait for it (or scancel " +
                               active.front() + ") before resubmitting");
    }
  }
  if (plan.indices.empty()) {
    std::cout << "every shard of " << o.out_dir.string() << " is complete; nothing to submit\n";
  } else if (args.no_submit) {
    std::cout << "wrote " << plan.script.string() << " (" << plan.indices.size() << " of "
              << plan.array_tasks << " array tasks); submit it with: sbatch "
              << plan.script.string() << "\n";
    return kExitOk;
  } else {
    const std::string job = sim::SubmitSlurmArray(plan, o);
    std::cout << "submitted Slurm job " << job << ": " << plan.indices.size() << " of "
              << plan.array_tasks << " array tasks (" << plan.script.string() << ")\n"
              << std::flush;
    if (!args.wait) {
      std::cout << "when it is done: vantage campaign merge --out " << o.out_dir.string() << " "
                << (o.out_dir / "shards").string() << "/shard-*\n";
      return kExitOk;
    }
    sim::WaitForSlurmJob(job, spec, o, &std::cerr);
  }
  const int n = sim::MergeSlurmShards(spec, o);
  std::cout << "merged " << n << " results of " << plan.array_tasks << " shards into "
            << (o.out_dir / "results.jsonl").string() << "\n"
            << "summary: " << (o.out_dir / "summary.md").string() << "\n";
  return kExitOk;
}

}  // namespace

void AddCampaignCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "campaign", "run many randomized episodes (seeds × policies) in worker processes");
  auto args = std::make_shared<CampaignArgs>();
  cmd->add_option("--seeds", args->seeds, "seed range A..B (inclusive)");
  cmd->add_option("--policies", args->policies, "comma-separated policies")->capture_default_str();
  cmd->add_option("--objects", args->objects, "object count range per scene")
      ->capture_default_str();
  cmd->add_option("--visible", args->visible, "target visible-fraction band, e.g. 0.2..0.6");
  cmd->add_flag("--graspable", args->graspable,
                "only targets an oracle knowing the pose could grasp (fair comparisons)");
  cmd->add_option("--jobs", args->jobs, "parallel workers (default: the core count)");
  cmd->add_option("--threads-per-episode", args->threads_per_episode,
                  "threads of each episode (default: the usable cores divided by --jobs, at "
                  "least 1; results do not depend on it)");
  cmd->add_option("--episode-timeout", args->timeout_s, "seconds before a worker is killed")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "campaign directory (default campaigns/seeds-A-B)");
  cmd->add_flag("--resume", args->resume, "continue the campaign in --out");
  cmd->add_option("--shard", args->shard, "run only seeds ≡ i (mod n)")->capture_default_str();
  cmd->add_option("--episode-arg", args->episode_args,
                  "an argument passed to every episode (repeatable), e.g. --episode-arg=--ablate "
                  "--episode-arg=no-priors");
  cmd->add_option("--worker", args->worker_mode,
                  "fork: each episode in a child forked from this process (no process start); "
                  "exec: a fresh `vantage episode` process per episode")
      ->check(CLI::IsMember({"fork", "exec"}))
      ->capture_default_str();
  cmd->add_option("--progress-every", args->progress_every_s,
                  "seconds between progress lines when stderr is not a terminal")
      ->capture_default_str();
  CLI::Option* slurm = cmd->add_flag(
      "--slurm", args->slurm,
      "write DIR/slurm/campaign.sbatch (array task i runs shard i/T) and submit it with sbatch");
  cmd->add_option("--array-tasks", args->array_tasks,
                  "Slurm array tasks T (default: one per 25 seeds; when resuming: as stored)")
      ->needs(slurm);
  cmd->add_option("--partition", args->partition, "Slurm partition (default: the cluster's)")
      ->needs(slurm);
  cmd->add_option("--slurm-arg", args->slurm_args,
                  "an extra #SBATCH option (repeatable), e.g. --slurm-arg=--time=04:00:00")
      ->needs(slurm);
  cmd->add_option("--failure-snapshots", args->failure_snapshots,
                  "at the end, re-run N failures with snapshots into DIR/failures (as vantage "
                  "report does; default 0)")
      ->excludes(slurm);
  CLI::Option* no_submit =
      cmd->add_flag("--no-submit", args->no_submit, "write the sbatch script only")->needs(slurm);
  cmd->add_flag("--wait", args->wait,
                "wait for the array, check every shard is complete and merge them into DIR")
      ->needs(slurm)
      ->excludes(no_submit);

  CLI::App* merge = cmd->add_subcommand("merge", "merge campaign directories (e.g. shards)");
  merge->add_option("dirs", args->merge_dirs, "campaign directories")->required();
  merge->add_option("--out", args->merge_out, "merged campaign directory")->required();
  merge->add_flag("--partial", args->merge_partial,
                  "merge even when (seed, policy) results of the campaign are missing");
  merge->callback([&action, args] {
    action = [args] {
      std::vector<std::filesystem::path> dirs(args->merge_dirs.begin(), args->merge_dirs.end());
      const int n = sim::MergeCampaigns(dirs, args->merge_out, !args->merge_partial);
      const std::size_t missing =
          sim::MissingItems(
              sim::ReadCampaignSpec(args->merge_out),
              sim::ReadResults(std::filesystem::path(args->merge_out) / "results.jsonl"))
              .size();
      std::cout << "merged " << n << " results into " << args->merge_out << "/results.jsonl"
                << (missing > 0 ? " (" + std::to_string(missing) + " missing)" : "") << "\n";
      return kExitOk;
    };
  });

  cmd->callback([&action, args, cmd] {
    if (cmd->got_subcommand("merge")) return;
    // Counts given explicitly must be usable: 0 used to mean "the default" silently.
    const auto given = [cmd](const char* name) { return cmd->get_option(name)->count() > 0; };
    const bool jobs_given = given("--jobs"), threads_given = given("--threads-per-episode"),
               tasks_given = given("--array-tasks");
    action = [args, jobs_given, threads_given, tasks_given] {
      if (jobs_given) CheckOptionRange("--jobs", args->jobs, 1, false, 1024);
      if (threads_given)
        CheckOptionRange("--threads-per-episode", args->threads_per_episode, 1, false, 256);
      if (tasks_given) CheckOptionRange("--array-tasks", args->array_tasks, 1, false, 10000);
      if (args->seeds.empty()) throw std::runtime_error("--seeds A..B is required");
      sim::CampaignSpec spec;
      spec.seeds = sim::ParseIntRange(args->seeds, "--seeds");
      if (spec.seeds.first < 0) throw std::runtime_error("--seeds: seeds must be ≥ 0");
      if (spec.seeds.size() > kMaxSeeds) {
        throw std::runtime_error("--seeds: '" + args->seeds + "' holds more than " +
                                 std::to_string(kMaxSeeds) + " seeds");
      }
      spec.policies = SplitPolicies(args->policies);
      spec.objects = sim::ParseIntRange(args->objects, "--objects");
      if (spec.objects.first < 1) throw std::runtime_error("--objects: at least 1 object");
      if (spec.objects.last > sim::kMaxSceneObjects) {
        throw std::runtime_error("--objects: " + args->objects + " goes beyond the " +
                                 std::to_string(sim::kMaxSceneObjects) + " objects a scene holds");
      }
      spec.graspable = args->graspable;
      if (!args->visible.empty()) {
        spec.visible = sim::ParseRealRange(args->visible, "--visible");
        if (spec.visible->lo < 0.0 || spec.visible->hi > 1.0) {
          throw std::runtime_error("--visible: the band must lie within 0..1");
        }
      }
      std::tie(spec.shard_index, spec.shard_count) = sim::ParseShard(args->shard);
      spec.episode_args = args->episode_args;
      sim::RunnerOptions options;
      options.out_dir = args->out.empty() ? std::filesystem::path("campaigns") /
                                                ("seeds-" + std::to_string(spec.seeds.first) + "-" +
                                                 std::to_string(spec.seeds.last))
                                          : std::filesystem::path(args->out);
      const std::string worker = WorkerOverride();
      options.episode_command = worker.empty() ? std::vector<std::string>{SelfExe(), "episode"}
                                               : std::vector<std::string>{worker};
      if (worker.empty() && args->worker_mode == "fork") {
        options.in_process = RunEpisodeCommand;
        // Loaded once in this process when there is something to run, timed with the campaign;
        // every forked worker inherits it (database, catalog, preparation).
        options.before_workers = [episode_args = spec.episode_args] {
          WarmEpisodeResources(episode_args);
        };
      }
      if (args->jobs < 0) throw std::runtime_error("--jobs must be at least 1");
      options.jobs = args->jobs > 0 ? args->jobs : UsableCores();
      if (!(args->timeout_s > 0.0)) throw std::runtime_error("--episode-timeout must be > 0");
      options.episode_timeout_s = args->timeout_s;
      if (!(args->progress_every_s >= 0.0)) {
        throw std::runtime_error("--progress-every must be ≥ 0");
      }
      options.progress_every_s = args->progress_every_s;
      // Threads per episode: the cores shared among the workers (never more threads than cores).
      if (args->failure_snapshots < 0) {
        throw std::runtime_error("--failure-snapshots must be ≥ 0");
      }
      if (args->threads_per_episode < 0) {
        throw std::runtime_error("--threads-per-episode must be at least 1");
      }
      options.episode_threads = args->threads_per_episode > 0
                                    ? args->threads_per_episode
                                    : std::max(1, UsableCores() / options.jobs);
      if (args->slurm) return RunOnSlurm(*args, spec, options.out_dir, worker);
      options.resume = args->resume;
      options.progress = &std::cerr;
      options.progress_is_tty = ::isatty(STDERR_FILENO) != 0;
      const sim::CampaignReport report = sim::RunCampaign(spec, options);
      std::cout << "campaign " << options.out_dir.string() << ": " << report.ran << " ran, "
                << report.skipped << " already done, of " << report.planned << " in "
                << report.wall_s << " s\n"
                << "results: " << (options.out_dir / "results.jsonl").string() << "\n"
                << "summary: " << (options.out_dir / "summary.md").string() << "\n";
      if (args->failure_snapshots > 0) {
        sim::FailureSnapshotOptions o;
        o.max_episodes = args->failure_snapshots;
        o.episode_command = options.episode_command;
        o.in_process = options.in_process;
        if (options.before_workers) options.before_workers();  // loaded once: a no-op when warm
        o.threads = UsableCores();
        o.episode_timeout_s = options.episode_timeout_s;
        o.log = &std::cout;
        for (const sim::FailureSnapshot& s : sim::SnapshotFailures(options.out_dir, o)) {
          std::cout << s.dir << ": " << s.images.size() << " snapshots"
                    << (s.note.empty() ? "" : "; " + s.note) << "\n";
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
