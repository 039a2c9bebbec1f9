// `vantage campaign`: many randomized episodes in worker processes (sim/campaign/campaign.h),
// locally or as a Slurm job array (sim/campaign/slurm.h), and `vantage campaign merge` to join
// shard directories.
//
// Test-only: VANTAGE_CAMPAIGN_WORKER=PROGRAM replaces `vantage episode` as the worker (the tests
// use a stand-in that is fast and can crash or hang on request).

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "planner/decision/policy.h"
#include "python/bridge/python_policy.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/failures.h"
#include "sim/campaign/slurm.h"
#include "sim/campaign/suite.h"
#include "sim/world/scene.h"
#include "sim/world/scene_generator.h"
#include "tools/vantage/campaign_worker.h"
#include "tools/vantage/command.h"

namespace vantage::tools {
namespace {

// The policies of --policies in order, as results name them; a Python policy
// (`py:FILE.py:CLASS`) is loaded once in a child process, which fails early for a missing file or
// class, and is named by its `name` (else its class name), its source kept in `sources`.
std::vector<std::string> SplitPolicies(const std::string& text,
                                       std::map<std::string, std::string>& sources) {
  std::vector<std::string> policies;
  std::stringstream s(text);
  std::string item;
  const std::vector<std::string> known = planner::PolicyNames();
  while (std::getline(s, item, ',')) {
    std::string name = item;
    if (python::IsPythonPolicySpec(item)) {
      name = python::CheckPythonPolicy(item);
      if (name.find('/') != std::string::npos || name == "." || name == "..") {
        throw std::runtime_error("--policies: the policy of " + item + " is named '" + name +
                                 "', which cannot name a directory (set its `name`)");
      }
      if (std::find(known.begin(), known.end(), name) != known.end()) {
        throw std::runtime_error("--policies: the policy of " + item + " is named '" + name +
                                 "', like the built-in one (set its `name` to another)");
      }
      sources[name] = item;
    } else if (std::find(known.begin(), known.end(), item) == known.end()) {
      std::string names;
      for (const std::string& n : known) names += (names.empty() ? "" : ", ") + n;
      throw std::runtime_error("--policies: unknown policy '" + item + "' (known: " + names +
                               ", or py:FILE.py:CLASS)");
    }
    if (std::find(policies.begin(), policies.end(), name) != policies.end()) {
      throw std::runtime_error("--policies: '" + name + "' is listed twice");
    }
    policies.push_back(name);
  }
  if (policies.empty()) throw std::runtime_error("--policies: no policy given");
  return policies;
}

// Seeds in one campaign at most (the plan is held in memory).
constexpr long long kMaxSeeds = 10'000'000;

struct CampaignArgs {
  std::string suite;
  std::string db;
  std::string seeds;
  std::string policies = "greedy,bfs";
  std::string objects = "4..10";
  std::string visible;
  bool graspable = false;
  std::optional<int> jobs;  ///< unset: the core count
  std::optional<int> threads_per_episode;
  int failure_snapshots = 0;
  double timeout_s = 600.0;
  std::string out;
  bool out_given = false;
  bool resume = false;
  bool repair = false;
  std::string shard = "0/1";
  std::vector<std::string> episode_args;
  double progress_every_s = 10.0;
  std::string worker_mode = "fork";
  bool slurm = false;
  std::optional<int> array_tasks;
  std::string partition;
  std::vector<std::string> slurm_args;
  bool no_submit = false;
  bool wait = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  bool merge_partial = false;
};

// "SIGINT", "SIGTERM", "SIGHUP" or "signal N".
std::string SignalName(int signal_number) {
  switch (signal_number) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

// --slurm: writes the array script and submits it; with --wait also waits and merges.
int RunOnSlurm(const CampaignArgs& args, const sim::CampaignSpec& spec,
               const std::filesystem::path& out_dir, const std::string& worker) {
  sim::SlurmOptions o;
  o.out_dir = out_dir;
  o.campaign_command = {SelfExe(), "campaign"};
  o.worker = worker;
  o.array_tasks = args.array_tasks.value_or(0);
  o.partition = args.partition;
  o.jobs_per_task = args.jobs.value_or(0);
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
  const bool existed = std::filesystem::exists(out_dir);
  sim::SlurmPlan plan;
  try {
    plan = sim::PrepareSlurmCampaign(spec, o);
  } catch (const std::exception&) {
    if (!existed) sim::UndoSlurmPreparation(o);  // a refused option leaves no directory behind
    throw;
  }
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
    std::string job;
    try {
      job = sim::SubmitSlurmArray(plan, o);
    } catch (const std::exception&) {
      // sbatch refused a new campaign (e.g. an unknown partition or sbatch option): no
      // campaign.json may stay behind to refuse the corrected command.
      if (plan.fresh) sim::UndoSlurmPreparation(o);
      throw;
    }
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

// The scene options a suite fixes, and --policies: the callback asks whether they were given.
struct SceneOptions {
  CLI::Option* policies = nullptr;
  CLI::Option* objects = nullptr;
  CLI::Option* visible = nullptr;
  CLI::Option* graspable = nullptr;
};

// Every option of `vantage campaign` (not those of `merge`), bound to `args`.
SceneOptions AddCampaignOptions(CLI::App* cmd, const std::shared_ptr<CampaignArgs>& args) {
  SceneOptions scene;
  cmd->add_option("--suite", args->suite,
                  "a benchmark suite: NAME of assets/suites/NAME.yaml, or a suite file (fixes the "
                  "scenes; --seeds and --policies override its dev seeds and policies)");
  cmd->add_option("--seeds", args->seeds,
                  "seed range A..B (inclusive); with a suite of scene files, scene indices");
  scene.policies =
      cmd->add_option("--policies", args->policies,
                      "comma-separated policies: greedy, bfs, random, py:FILE.py:CLASS (Python)")
          ->capture_default_str();
  scene.objects = cmd->add_option("--objects", args->objects, "object count range per scene")
                      ->capture_default_str();
  scene.visible =
      cmd->add_option("--visible", args->visible, "target visible-fraction band, e.g. 0.2..0.6");
  scene.graspable =
      cmd->add_flag("--graspable", args->graspable,
                    "only targets an oracle knowing the pose could grasp (fair comparisons)");
  cmd->add_option("--db", args->db,
                  "object database directory for every episode (default assets/objects)");
  cmd->add_option("--jobs", args->jobs, "parallel workers (default: the core count)");
  cmd->add_option("--threads-per-episode", args->threads_per_episode,
                  "threads of each episode (default: the usable cores divided by --jobs, at "
                  "least 1; results do not depend on it)");
  cmd->add_option("--episode-timeout", args->timeout_s, "seconds before a worker is killed")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "campaign directory (default campaigns/seeds-A-B)")
      ->each([args](const std::string&) { args->out_given = true; });
  CLI::Option* resume = cmd->add_flag("--resume", args->resume, "continue the campaign in --out");
  cmd->add_flag("--repair", args->repair,
                "with --resume: move the lines of results.jsonl that cannot count (not result "
                "lines, outside the campaign, repeated) to results.rejected.jsonl and redo "
                "their episodes, instead of refusing")
      ->needs(resume);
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

  return scene;
}

// `vantage campaign merge DIRS --out DIR [--partial]`.
void AddMergeCommand(CLI::App* cmd, const std::shared_ptr<CampaignArgs>& args, Action& action) {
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
}

// The campaign the arguments ask for: a suite's (with --seeds and --policies overriding its own)
// or random clutter from the scene options; seeds, shard, episode arguments and database checked.
// `scene_option`: a scene option given (refused with a suite).
sim::CampaignSpec CampaignSpecOf(const CampaignArgs& args, bool policies_given,
                                 const std::string& scene_option) {
  // Counts given explicitly must be usable (unset: their defaults).
  if (args.jobs) CheckOptionRange("--jobs", *args.jobs, 1, false, 1024);
  if (args.threads_per_episode) {
    CheckOptionRange("--threads-per-episode", *args.threads_per_episode, 1, false, 256);
  }
  if (args.array_tasks) CheckOptionRange("--array-tasks", *args.array_tasks, 1, false, 10000);
  sim::CampaignSpec spec;
  if (!args.suite.empty()) {
    const sim::Suite suite = sim::FindSuite(args.suite);
    if (!scene_option.empty()) {
      throw std::runtime_error(scene_option + ": the suite '" + suite.name +
                               "' fixes the scenes; run the suite as it is, or give the "
                               "scene options without --suite");
    }
    spec = sim::SuiteCampaign(suite);
    if (!args.seeds.empty()) {
      spec.seeds = sim::ParseIntRange(args.seeds, "--seeds");
      if (!suite.scenes.empty() && (spec.seeds.first < 0 || spec.seeds.last > suite.seeds.last)) {
        throw std::runtime_error(
            "--seeds: the suite '" + suite.name + "' has " + std::to_string(suite.scenes.size()) +
            " scene files; their indices are 0.." + std::to_string(suite.seeds.last));
      }
    }
    if (policies_given) spec.policies = SplitPolicies(args.policies, spec.policy_sources);
  } else {
    if (args.seeds.empty()) {
      throw std::runtime_error("--seeds A..B is required (or --suite NAME)");
    }
    spec.seeds = sim::ParseIntRange(args.seeds, "--seeds");
    spec.policies = SplitPolicies(args.policies, spec.policy_sources);
    spec.objects = sim::ParseIntRange(args.objects, "--objects");
    if (spec.objects.first < 1) throw std::runtime_error("--objects: at least 1 object");
    if (spec.objects.last > sim::kMaxSceneObjects) {
      throw std::runtime_error("--objects: " + args.objects + " goes beyond the " +
                               std::to_string(sim::kMaxSceneObjects) + " objects a scene holds");
    }
    spec.graspable = args.graspable;
    if (!args.visible.empty()) {
      spec.visible = sim::ParseRealRange(args.visible, "--visible");
      if (spec.visible->lo < 0.0 || spec.visible->hi > 1.0) {
        throw std::runtime_error("--visible: the band must lie within 0..1");
      }
      // A band no scene can meet is refused now, not as an error per episode.
      const std::string why = sim::CheckVisibleBand({spec.visible->lo, spec.visible->hi},
                                                    static_cast<int>(spec.objects.first));
      if (!why.empty()) {
        throw std::runtime_error("--visible " + args.visible + ": " + why +
                                 (spec.objects.first < 2
                                      ? " (--objects " + args.objects + " draws " +
                                            std::to_string(spec.objects.first) + ")"
                                      : std::string()));
      }
    }
  }
  if (spec.seeds.first < 0) throw std::runtime_error("--seeds: seeds must be ≥ 0");
  if (spec.seeds.size() > kMaxSeeds) {
    throw std::runtime_error("--seeds: '" + args.seeds + "' holds more than " +
                             std::to_string(kMaxSeeds) + " seeds");
  }
  std::tie(spec.shard_index, spec.shard_count) = sim::ParseShard(args.shard);
  spec.episode_args = args.episode_args;
  if (!args.db.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(args.db, ec)) {
      throw std::runtime_error("--db: " + args.db + " is not a directory");
    }
    for (const std::string& a : spec.episode_args) {
      if (a == "--db" || a.rfind("--db=", 0) == 0) {
        throw std::runtime_error("--db: the database is also given as --episode-arg=" + a +
                                 "; give it once, as --db");
      }
    }
    spec.db = std::filesystem::absolute(args.db).lexically_normal().string();
  }
  return spec;
}

// How the campaign runs: its directory, the worker (forked or a `vantage episode` process, or the
// $VANTAGE_WORKER override `worker`), jobs, timeouts, progress, threads per episode.
sim::RunnerOptions RunnerOptionsOf(const CampaignArgs& args, const sim::CampaignSpec& spec,
                                   const std::string& worker) {
  sim::RunnerOptions options;
  const std::string range =
      std::to_string(spec.seeds.first) + "-" + std::to_string(spec.seeds.last);
  options.out_dir = !args.out.empty() ? std::filesystem::path(args.out)
                    : spec.suite.empty()
                        ? std::filesystem::path("campaigns") / ("seeds-" + range)
                        : std::filesystem::path("campaigns") / (spec.suite + "-" + range);
  options.episode_command = worker.empty() ? std::vector<std::string>{SelfExe(), "episode"}
                                           : std::vector<std::string>{worker};
  if (worker.empty() && args.worker_mode == "fork") {
    options.in_process = RunEpisodeCommand;
    // Loaded once in this process when there is something to run, timed with the campaign;
    // every forked worker inherits it (database, catalog, preparation).
    std::vector<std::string> warm_args = spec.episode_args;
    if (!spec.db.empty()) warm_args.insert(warm_args.end(), {"--db", spec.db});
    options.before_workers = [warm_args] { WarmEpisodeResources(warm_args); };
  }
  options.jobs = args.jobs.value_or(UsableCores());
  if (!(args.timeout_s > 0.0)) throw std::runtime_error("--episode-timeout must be > 0");
  options.episode_timeout_s = args.timeout_s;
  if (!(args.progress_every_s >= 0.0)) {
    throw std::runtime_error("--progress-every must be ≥ 0");
  }
  options.progress_every_s = args.progress_every_s;
  // Threads per episode: the cores shared among the workers (never more threads than cores).
  if (args.failure_snapshots < 0) {
    throw std::runtime_error("--failure-snapshots must be ≥ 0");
  }
  options.episode_threads =
      args.threads_per_episode.value_or(std::max(1, UsableCores() / options.jobs));
  return options;
}

// --failure-snapshots N: re-runs up to N failures with snapshots into DIR/failures.
void SnapshotCampaignFailures(int max_episodes, const sim::RunnerOptions& options) {
  sim::FailureSnapshotOptions o;
  o.max_episodes = max_episodes;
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

// Runs the campaign the arguments ask for (locally, or on Slurm); prints where the results went.
int RunCampaignArgs(const CampaignArgs& args, bool policies_given,
                    const std::string& scene_option) {
  const sim::CampaignSpec spec = CampaignSpecOf(args, policies_given, scene_option);
  if (args.out_given && args.out.empty()) throw std::runtime_error("--out: empty path");
  const std::string worker = WorkerOverride();
  sim::RunnerOptions options = RunnerOptionsOf(args, spec, worker);
  if (args.slurm) return RunOnSlurm(args, spec, options.out_dir, worker);
  options.resume = args.resume;
  options.repair = args.repair;
  options.progress = &std::cerr;
  options.progress_is_tty = ::isatty(STDERR_FILENO) != 0;
  const sim::CampaignReport report = sim::RunCampaign(spec, options);
  std::cout << "campaign " << options.out_dir.string() << ": " << report.ran << " ran, "
            << report.skipped << " already done, of " << report.planned << " in " << report.wall_s
            << " s\n"
            << "results: " << (options.out_dir / "results.jsonl").string() << "\n"
            << "summary: " << (options.out_dir / "summary.md").string() << "\n"
            << std::flush;
  if (report.stopped_by_signal != 0) {
    std::cerr << "vantage: error: campaign " << options.out_dir.string() << " stopped by "
              << SignalName(report.stopped_by_signal) << " with "
              << report.planned - report.skipped - report.ran
              << " episodes not done; the summary holds what is done; finish it with the "
                 "same command and --resume\n";
    return 128 + report.stopped_by_signal;
  }
  if (report.to_redo > 0) {
    std::cerr << "vantage: error: campaign " << options.out_dir.string() << ": " << report.to_redo
              << " episodes failed for an environmental reason (the disk full, a signal "
                 "from outside; see results.jsonl's \"environmental\"); they are left out "
                 "of the summary: redo them with the same command and --resume\n";
    return kExitError;
  }
  if (args.failure_snapshots > 0) SnapshotCampaignFailures(args.failure_snapshots, options);
  return kExitOk;
}

}  // namespace

void AddCampaignCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "campaign", "run many randomized episodes (seeds × policies) in worker processes");
  auto args = std::make_shared<CampaignArgs>();
  const SceneOptions scene = AddCampaignOptions(cmd, args);
  AddMergeCommand(cmd, args, action);
  cmd->callback([&action, args, cmd, scene] {
    if (cmd->got_subcommand("merge")) return;
    const bool policies_given = scene.policies->count() > 0;
    // Options that define the scenes, refused with a suite (the suite fixes them).
    std::string scene_option;
    if (scene.objects->count() > 0) scene_option = "--objects";
    if (scene.visible->count() > 0) scene_option = "--visible";
    if (scene.graspable->count() > 0) scene_option = "--graspable";
    action = [args, policies_given, scene_option] {
      return RunCampaignArgs(*args, policies_given, scene_option);
    };
  });
}

}  // namespace vantage::tools
