// `vantage episode`: one closed-loop episode (sim/episode/episode.h) from a scene file.

#include <iostream>

#include "planner/objects/object_database.h"
#include "sim/episode/episode.h"
#include "sim/robot/pr2.h"
#include "sim/world/scene.h"
#include "tools/vantage/command.h"

namespace vantage::tools {

void AddEpisodeCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "episode",
      "run one closed-loop episode: settle, scan, recognise, move, ..., grasp; score it");
  struct Args {
    std::string scene;
    std::string policy = "greedy";
    std::string params;
    std::string out;
    std::string db;
    std::string preset = "pr2";
    bool snapshots = false;
    bool clouds = false;
    bool plots = false;
    int max_observations = 0;
    int threads = 2;
    std::vector<std::string> ablations;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--scene", args->scene, "scene YAML file (see assets/scenes/)")->required();
  cmd->add_option("--policy", args->policy, "greedy | bfs | random")->capture_default_str();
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
  cmd->add_option("--ablate", args->ablations,
                  "oracle-segmentation | no-priors | no-symmetry (repeatable)");
  cmd->callback([&action, args] {
    action = [args] {
      const std::filesystem::path scene_path = args->scene;
      const sim::Scene scene = sim::LoadScene(scene_path);
      const planner::ObjectDatabase database = planner::ObjectDatabase::Load(
          args->db.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(args->db));
      const sim::Pr2Model pr2 = sim::Pr2Model::LoadDefault();
      sim::EpisodeOptions options;
      options.scene_name = scene_path.stem().string();
      options.policy = args->policy;
      if (!args->params.empty()) options.params_file = args->params;
      options.out_dir =
          args->out.empty()
              ? std::filesystem::path("runs") /
                    (options.scene_name + "-" + args->policy + "-" + std::to_string(scene.seed))
              : std::filesystem::path(args->out);
      options.snapshots = args->snapshots;
      options.clouds = args->clouds;
      options.max_observations = args->max_observations;
      options.threads = args->threads;
      options.ablations = args->ablations;
      options.laser_preset = args->preset;
      const sim::EpisodeSummary summary =
          sim::RunEpisode(scene, options, database, pr2, &std::cout);
      std::cout << "wrote " << summary.episode_json.string() << "\n";
      if (args->plots) RunPythonTool("plot_episode.py", {summary.episode_json.string()});
      return kExitOk;
    };
  });
}

}  // namespace vantage::tools
