// `vantage episode`: one closed-loop episode (sim/episode/episode.h) from a scene file.

#include <iostream>
#include <memory>

#include "planner/objects/object_database.h"
#include "planner/planner.h"
#include "python/bridge/python_policy.h"
#include "sim/campaign/campaign.h"
#include "sim/episode/episode.h"
#include "sim/laser/laser.h"
#include "sim/robot/pr2.h"
#include "sim/world/scene.h"
#include "sim/world/scene_generator.h"
#include "tools/vantage/command.h"
#include "tools/vantage/episode_args.h"

namespace vantage::tools {
namespace {

// What the episodes of one process share. A campaign's parent loads it before forking its
// workers (WarmEpisodeResources), so every worker inherits the database, the PR2 model, the
// catalog's meshes and the database preparation instead of loading them per episode.
struct Resources {
  std::filesystem::path db_dir;
  std::unique_ptr<const planner::ObjectDatabase> database;
  std::unique_ptr<const sim::Pr2Model> pr2;
  std::unique_ptr<const sim::ObjectCatalog> catalog;
  sim::PreparationCache preparations;
};

// `start_for`, when given, starts the database preparation for those parameters as soon as the
// database is loaded, so that it runs while the meshes load and the episode starts.
Resources& SharedResources(const std::string& db_arg,
                           const planner::PerceptionParams* start_for = nullptr) {
  static Resources shared;
  const std::filesystem::path dir =
      db_arg.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(db_arg);
  if (!shared.database || shared.db_dir != dir) {
    Resources fresh;
    fresh.db_dir = dir;
    fresh.database =
        std::make_unique<const planner::ObjectDatabase>(planner::ObjectDatabase::Load(dir));
    if (start_for != nullptr) fresh.preparations.Start(*fresh.database, *start_for);
    fresh.catalog = std::make_unique<const sim::ObjectCatalog>(
        sim::ObjectCatalog::FromDatabase(*fresh.database));
    fresh.pr2 = std::make_unique<const sim::Pr2Model>(sim::Pr2Model::LoadDefault());
    shared = std::move(fresh);
  }
  if (start_for != nullptr) shared.preparations.Start(*shared.database, *start_for);
  return shared;
}

// Every value given to `flag` in `args` (`--flag V` or `--flag=V`), in order; empty when absent.
std::vector<std::string> FlagValues(const std::vector<std::string>& args, const std::string& flag) {
  std::vector<std::string> values;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == flag && i + 1 < args.size()) values.push_back(args[i + 1]);
    if (args[i].rfind(flag + "=", 0) == 0) values.push_back(args[i].substr(flag.size() + 1));
  }
  return values;
}

}  // namespace

void WarmEpisodeResources(const std::vector<std::string>& episode_args) {
  const std::vector<std::string> db = FlagValues(episode_args, "--db");
  Resources& shared = SharedResources(db.empty() ? std::string() : db.back());
  sim::EpisodeOptions options;
  const std::vector<std::string> params = FlagValues(episode_args, "--params");
  if (!params.empty()) options.params_file = params.back();
  // Unknown names are left out here: the episode itself refuses them.
  for (const std::string& name : FlagValues(episode_args, "--ablate")) {
    try {
      options.ablations.push_back(planner::ParseAblation(name));
    } catch (const std::runtime_error&) {
    }
  }
  shared.preparations.Get(*shared.database, sim::EpisodePerceptionParams(options));
}

sim::EpisodeSummary RunEpisodeArgs(const EpisodeArgs& args, std::ostream* log,
                                   const PolicyFactory& policy) {
  // A Python policy is loaded first: a missing file or class fails before anything is built.
  PolicyFactory make_policy = policy;
  std::string policy_label = args.policy;
  if (!make_policy && python::IsPythonPolicySpec(args.policy)) {
    policy_label = python::ParsePolicySpec(args.policy).class_name;
    make_policy = python::LoadPythonPolicy(args.policy);
  }
  // A forked worker exits without finalising Python: what the policy printed goes out now.
  struct FlushPython {
    ~FlushPython() { python::FlushPythonOutput(); }
  } flush_python;
  if (args.scene.empty() && args.seed < 0) {
    throw std::runtime_error("give --scene FILE or --seed N");
  }
  // The command line's bounds (its own check also refuses a 0 given for the defaults).
  if (args.settle_timeout_s != 0.0) {
    CheckOptionRange("--settle-timeout", args.settle_timeout_s, 0, true, 600);
  }
  CheckOptionRange("--objects", args.objects, 1, false, sim::kMaxSceneObjects);
  CheckOptionRange("--threads", args.threads, 1, false, 256);
  if (args.max_observations != 0) {
    CheckOptionRange("--max-observations", args.max_observations, 1, false, 1000);
  }
  if (args.graspable && !args.scene.empty()) {
    throw std::runtime_error("--graspable chooses a random scene's target: give it with --seed");
  }
  // What the database preparation depends on is known before anything is loaded.
  // The params file is read once, here; every later use takes the loaded copy.
  std::vector<planner::Ablation> ablations;
  for (const std::string& name : args.ablations) ablations.push_back(planner::ParseAblation(name));
  std::optional<std::filesystem::path> params_file;
  if (!args.params.empty()) params_file = args.params;
  std::optional<planner::PlannerParams> loaded;
  if (params_file) loaded = planner::LoadPlannerParams(params_file);
  sim::EpisodeOptions early;
  early.params = loaded;
  early.ablations = ablations;
  early.threads = args.threads;
  const planner::PerceptionParams perception = sim::EpisodePerceptionParams(early);
  Resources& shared = SharedResources(args.db, &perception);
  const planner::ObjectDatabase& database = *shared.database;
  const sim::Pr2Model& pr2 = *shared.pr2;
  sim::EpisodeOptions options;
  options.preparations = &shared.preparations;
  options.catalog = shared.catalog.get();
  sim::Scene scene;
  if (!args.scene.empty()) {
    scene = sim::LoadScene(args.scene);
    options.scene_name = std::filesystem::path(args.scene).stem().string();
  } else {
    sim::RandomSceneSpec spec;
    spec.seed = static_cast<std::uint64_t>(args.seed);
    spec.objects = args.objects;
    if (!args.visible.empty()) {
      const sim::RealRange band = sim::ParseRealRange(args.visible, "--visible");
      spec.visible = std::make_pair(band.lo, band.hi);
      if (const std::string why = sim::CheckVisibleBand(*spec.visible, args.objects);
          !why.empty()) {
        throw std::runtime_error("--visible " + args.visible + ": " + why);
      }
    }
    sim::EpisodeOptions condition_options;
    condition_options.params = loaded;
    if (args.graspable) {
      spec.target_condition = sim::GraspableTargetCondition(database, pr2, condition_options);
    }
    // The views the planner may visit from the start view stay clear of the clutter.
    spec.ring = sim::EpisodeDecisionParams(condition_options).grid;
    sim::WorldOptions world_options;
    if (args.settle_timeout_s > 0.0) world_options.settle_timeout_s = args.settle_timeout_s;
    const sim::GeneratedScene generated = sim::GenerateScene(
        spec, *shared.catalog, pr2, sim::LaserPreset(args.preset), args.threads, world_options);
    scene = generated.scene;
    options.scene_generation = generated.rejections;
    options.scene_name = "seed-" + std::to_string(args.seed) + (args.graspable ? "-graspable" : "");
  }
  options.policy = args.policy;
  options.params_file = params_file;
  options.params = loaded;
  options.out_dir = args.out.empty()
                        ? std::filesystem::path("runs") / (options.scene_name + "-" + policy_label +
                                                           "-" + std::to_string(scene.seed))
                        : std::filesystem::path(args.out);
  options.snapshots = args.snapshots;
  options.clouds = args.clouds;
  options.max_observations = args.max_observations;
  options.threads = args.threads;
  options.settle_timeout_s = args.settle_timeout_s;
  options.ablations = ablations;
  options.laser_preset = args.preset;
  if (!make_policy) return sim::RunEpisode(scene, options, database, pr2, log);
  // An outside policy also sees the belief, the latest scan and f, read from the episode.
  const sim::Episode* running = nullptr;
  options.make_policy = [&make_policy, &running] {
    return make_policy([&running] {
      python::PolicyExtras extras;
      const planner::Recognizer* recognizer = running->recognizer();
      extras.belief = &recognizer->belief();
      extras.scan = &running->latest_scan();
      if (const planner::StepRecord* pending = recognizer->pending_record()) {
        extras.utility = pending->utility;  // the step that awaits this choice
      }
      return extras;
    });
  };
  sim::Episode episode(scene, options, database, pr2, log);
  running = &episode;
  episode.Reset();
  while (!episode.Done()) episode.Step();
  return episode.Result();
}

void AddEpisodeCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "episode",
      "run one closed-loop episode: settle, scan, recognise, move, ..., grasp; score it");
  auto args = std::make_shared<EpisodeArgs>();
  CLI::Option* scene_opt =
      cmd->add_option("--scene", args->scene, "scene YAML file (see assets/scenes/)");
  CLI::Option* seed_opt =
      cmd->add_option("--seed", args->seed, "a random clutter scene from this seed instead");
  scene_opt->excludes(seed_opt);
  cmd->add_option("--objects", args->objects, "with --seed: objects on the table")
      ->capture_default_str();
  cmd->add_option("--visible", args->visible,
                  "with --seed: the target's visible-fraction band from the start view, A..B");
  cmd->add_flag("--graspable", args->graspable,
                "with --seed: only a target an oracle knowing its pose could grasp");
  cmd->add_option("--policy", args->policy,
                  "greedy | bfs | random | py:FILE.py:CLASS (a Python policy)")
      ->capture_default_str();
  cmd->add_option("--params", args->params, "YAML with perception: and decision: parameters");
  cmd->add_option("--out", args->out, "output directory (default runs/<scene>-<policy>-<seed>)");
  cmd->add_option("--db", args->db, "object database directory (default assets/objects)");
  cmd->add_option("--preset", args->preset, "laser preset: pr2 | utm30lx")->capture_default_str();
  cmd->add_flag("--snapshots", args->snapshots, "write step_K.png per observation");
  cmd->add_flag("--clouds", args->clouds, "write step_K.pcd per observation");
  cmd->add_flag("--plots", args->plots,
                "write utility.png and probabilities.png (tools/plot_episode.py)");
  cmd->add_option("--max-observations", args->max_observations,
                  "observation budget (default: the decision parameters' 10)");
  cmd->add_option("--threads", args->threads, "worker threads (results do not depend on it)")
      ->capture_default_str();
  CLI::Option* settle_opt =
      cmd->add_option("--settle-timeout", args->settle_timeout_s,
                      "simulated seconds the clutter may take to settle, in (0, 600] (default 10)");
  CLI::Option* max_obs_opt = cmd->get_option("--max-observations");
  // The bounds of the numbers given on the command line (README, "Bad input"): beyond them an
  // episode is refused before anything loads.
  const auto CheckEpisodeArgs = [settle_opt, max_obs_opt](const EpisodeArgs& a) {
    if (settle_opt->count() > 0) {
      CheckOptionRange("--settle-timeout", a.settle_timeout_s, 0, true, 600);
    }
    CheckOptionRange("--objects", a.objects, 1, false, sim::kMaxSceneObjects);
    CheckOptionRange("--threads", a.threads, 1, false, 256);
    if (max_obs_opt->count() > 0) {
      CheckOptionRange("--max-observations", a.max_observations, 1, false, 1000);
    }
  };
  cmd->add_option("--ablate", args->ablations,
                  "oracle-segmentation | no-priors | no-symmetry (repeatable)");
  cmd->callback([&action, args, CheckEpisodeArgs] {
    action = [args, CheckEpisodeArgs] {
      if (args->scene.empty() && args->seed < 0) {
        throw std::runtime_error("give --scene FILE or --seed N");
      }
      CheckEpisodeArgs(*args);
      const sim::EpisodeSummary summary = RunEpisodeArgs(*args, &std::cout);
      std::cout << "wrote " << summary.episode_json.string() << "\n";
      std::cout.flush();  // our lines before the plot script's
      if (args->plots) RunPythonTool("plot_episode.py", {summary.episode_json.string()});
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
