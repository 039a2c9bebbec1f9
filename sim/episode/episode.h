#pragma once
/// @file
/// One closed-loop episode: build and settle the world, place the PR2 at the start view, sweep
/// the laser, hand the scan to the planner's Recognizer, drive the base and torso where it says,
/// sweep again, until it grasps, gives up or runs out of observations; then score the outcome
/// against ground truth. Only planner::Scan crosses to the planner (except under the explicit
/// oracle-segmentation ablation); ground truth stays here.

#include <filesystem>
#include <functional>
#include <future>
#include <iosfwd>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "planner/objects/object_database.h"
#include "planner/perception/perception.h"
#include "sim/robot/pr2.h"
#include "sim/world/object_catalog.h"
#include "sim/world/scene.h"
#include "sim/world/world.h"

namespace vantage::sim {

inline constexpr const char* kEpisodeSchema = "vantage.episode/2";

/// The ablations a study may switch on; each is recorded in episode.json's inputs.
inline constexpr const char* kAblations[] = {"oracle-segmentation", "no-priors", "no-symmetry"};

/// Database preparations (planner::PrepareDatabase: per class and stable pose the features and
/// lookup tables registration needs) kept for reuse across episodes. A campaign prepares once in
/// its parent process and every forked worker reads the copy it inherited; without one, each
/// episode prepares its own (about a fifth of an episode's CPU time). An entry is keyed by the
/// database's directory and classes and by the perception parameters except `threads` (which
/// does not change the result), so a mismatched entry is never used.
class PreparationCache {
 public:
  /// Starts preparing the entry in the background and returns at once (nothing when it is
  /// there or under way already): a lone episode overlaps it with loading meshes and scanning.
  void Start(const planner::ObjectDatabase& database, const planner::PerceptionParams& params);
  /// The entry: prepared now when it was not, waited for when it is under way. Thread-safe.
  /// @throws what PrepareDatabase throws (a failed background preparation rethrows here).
  const planner::PreparedDatabase& Get(const planner::ObjectDatabase& database,
                                       const planner::PerceptionParams& params);
  size_t size() const;

 private:
  using Entry = std::shared_future<std::shared_ptr<const planner::PreparedDatabase>>;
  Entry Find(const planner::ObjectDatabase& database, const planner::PerceptionParams& params,
             std::launch launch);
  std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
  std::map<std::string, Entry> entries_;
};

struct EpisodeOptions {
  std::string scene_name = "scene";  ///< for records and the default output directory
  std::string policy = "greedy";     ///< planner::PolicyNames()
  std::optional<std::filesystem::path> params_file;  ///< YAML: `perception:` and `decision:`
  std::filesystem::path out_dir;  ///< where episode.json (and the rest) go; must be writable
  bool snapshots = false;         ///< step_K.png per observation
  bool clouds = false;            ///< step_K.pcd per observation
  int max_observations = 0;       ///< 0: the decision parameters' default
  std::vector<std::string> ablations;
  int threads = 2;  ///< laser, registration, action selection; never in outputs
  std::string laser_preset = "pr2";
  int snapshot_width_px = 640;
  int snapshot_height_px = 480;
  /// Simulated seconds the world may take to settle before "did not settle" (0: the world's
  /// default, WorldOptions::settle_timeout_s).
  double settle_timeout_s = 0.0;
  /// Shared across episodes when set (a campaign's parent fills it before forking workers);
  /// otherwise the episode prepares the database itself. Never changes the outputs.
  PreparationCache* preparations = nullptr;
  /// The catalog built from the episode's database, when the caller already has one (saves
  /// loading every class's mesh again); must be ObjectCatalog::FromDatabase(database).
  const ObjectCatalog* catalog = nullptr;
};

/// The perception parameters an episode with these options uses (the params file's
/// `perception:` section, threads and ablations applied), e.g. to warm a PreparationCache.
/// @throws std::runtime_error for a params file that does not load.
planner::PerceptionParams EpisodePerceptionParams(const EpisodeOptions& options);

/// A RandomSceneSpec::target_condition for fair campaigns: a target is accepted only when an
/// oracle that knew its pose could grasp it (FeasibleTrueGrasps at its settled pose, with the
/// reach band of the decision parameters in `options.params_file`, is not empty); otherwise the
/// answer names the class and why. @throws std::runtime_error for a params file that does not
/// load; the condition itself throws for a target of a class the database lacks.
std::function<std::string(const World&, const std::string&)> GraspableTargetCondition(
    const planner::ObjectDatabase& database, const Pr2Model& pr2, const EpisodeOptions& options);

/// What the caller prints and a campaign reads (the full story is in episode.json).
struct EpisodeSummary {
  std::string outcome;  ///< success | wrong_class | wrong_pose | infeasible_grasp | gave_up |
                        ///< budget_exhausted | error
  std::string reason;   ///< why, for every outcome but success
  int observations = 0;
  double cost = 0.0;
  double robot_time_s = 0.0;
  std::filesystem::path episode_json;
};

/// Scoring tolerances (defaults from the episodes issue).
struct ScoringParams {
  double max_translation_error_m = 0.02;
  double max_yaw_error_rad = 0.2617993877991494;  ///< 15°
};

/// Rotation error between a chosen and the true object orientation, modulo the class's
/// symmetry: for a class whose every label is a body of revolution about O's z axis only the
/// tilt between the z axes counts; n-fold symmetry takes the best of the n rotations.
double RotationErrorModuloSymmetry(const planner::ObjectClass& object_class,
                                   const Eigen::Matrix3d& R_W_true,
                                   const Eigen::Matrix3d& R_W_chosen);

/// Runs one episode and writes `options.out_dir/episode.json` atomically (plus snapshots and
/// clouds on request). Prints one line per step and a summary to `log` (if not null).
/// @throws std::runtime_error for bad input (unknown policy or ablation, a scene that does not
///         settle, a target hidden from the start view, an unwritable directory); nothing
///         half-written remains.
EpisodeSummary RunEpisode(const Scene& scene, const EpisodeOptions& options,
                          const planner::ObjectDatabase& database, const Pr2Model& pr2,
                          std::ostream* log);

}  // namespace vantage::sim
