#pragma once
/// @file
/// One campaign result line per (seed, policy) in `results.jsonl`, and the file's reader and
/// appender. The campaign's parent process is the only writer; each line goes out in a single
/// write(2) on an O_APPEND descriptor, and a reader ignores (and resume truncates) a trailing
/// line without its newline, so the file holds whole lines only even after kill -9.

#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/campaign/truth_probe_summary.h"

namespace vantage::sim {

/// Outcomes an episode or its worker can end with. The first seven are the episode's own
/// (episode.json "result"); `timeout` and `error` with a signal come from the campaign runner.
inline constexpr const char* kOutcomes[] = {
    "success", "wrong_class",      "wrong_pose", "infeasible_grasp",
    "gave_up", "budget_exhausted", "error",      "timeout"};

/// The schema of the lines this version writes: version 2 added `schema` itself, `recognized`,
/// `success`, `scene_draws`, `scene_start_views` and `scene`; version 3 added `truth_probe`.
/// A line without `schema` is version 1 and reads with those unknown; a version 2 line reads
/// without a truth probe.
inline constexpr const char* kResultSchema = "vantage.result/3";

struct ResultLine {
  long long seed = 0;
  std::string policy;
  std::string result;  ///< one of kOutcomes
  std::string reason;  ///< why, for every outcome but success
  /// A stable category of the reason without numbers or poses, what summaries group failures
  /// by: the episode's own `result.reason_kind` (e.g. "no_feasible_grasp", "budget_exhausted",
  /// "wrong_class", "rotation", "gripper_collision"), the runner's for its outcomes ("timeout",
  /// "signal_11", "exit_status_1", "unreadable_result"), else DeriveReasonKind. Empty on success.
  std::string reason_kind;
  int observations = 0;
  double cost = 0.0;               ///< eq. 11 total
  double robot_time_s = 0.0;       ///< simulated motion + sweep time
  int objects = 0;                 ///< objects in the scene
  double visible_fraction = -1.0;  ///< target's visible fraction from the start view; -1 unknown
  std::string target_class;  ///< the target's true class (episode.json truth.class); "" unknown
  /// Whether an oracle knowing the pose could grasp the target (episode.json
  /// truth.oracle_graspable): 1 yes, 0 no, −1 unknown (results from before it was recorded).
  int oracle_graspable = -1;
  /// The planner's estimate at stop had the true class and pose modulo symmetry (episode.json
  /// result.recognized): 1 yes, 0 no, −1 unknown (version 1 lines, errors, timeouts).
  int recognized = -1;
  /// Recognized and the grasp worked (result.success): 1, 0, or −1 unknown; see Success().
  int success = -1;
  /// Scenes drawn / start views tried until the episode's random scene was accepted
  /// (episode.json scene_generation); −1 unknown or a scene file.
  int scene_draws = -1;
  int scene_start_views = -1;
  /// The scene file's name (episode.json inputs.scene) in a campaign over scene files, where
  /// `seed` is the scene's index in the suite; "" for random scenes.
  std::string scene;
  /// The episode's truth-probe totals (episode.json "truth_probe"); nullopt for results from
  /// before the probe or from the runner's own outcomes.
  std::optional<TruthProbeTotals> truth_probe;
  double wall_s = 0.0;  ///< the worker's wall time (not part of result comparisons)
  /// The worker failed for a reason outside the episode (the disk full, a signal a user or the
  /// system sent): not a result of the method, redone by `--resume`. Written to results.jsonl
  /// as `"environmental": true` only when set.
  bool environmental = false;

  /// The success metric: `success` when known, else (older lines) whether the outcome is
  /// "success" — the same thing, as an outcome of success needs the grasped pose right.
  bool Success() const { return success >= 0 ? success == 1 : result == "success"; }

  /// Everything but wall_s, as one compact JSON object (keys in a fixed order).
  std::string ToJsonLine() const;
  /// @throws std::runtime_error when the line is not a result object.
  static ResultLine FromJson(const std::string& line);
  /// Equality of the results proper (wall time excluded).
  bool SameResult(const ResultLine& other) const;
};

/// The reason kinds of the outcomes the campaign runner writes itself, for a worker that did not
/// deliver its episode's result. In results.jsonl (ResultLine::reason_kind, a string, as the
/// episode's own kinds are an open set) they read "timeout", "signal_N", "exit_status_N" and
/// "unreadable_result" (ToString, ParseWorkerFailureKind).
struct WorkerFailureKind {
  enum class Kind {
    kTimeout,           ///< killed for being over the episode timeout (outcome timeout)
    kSignal,            ///< killed by signal `number` (outcome error)
    kExitStatus,        ///< exited with status `number` ≠ 0 (outcome error)
    kUnreadableResult,  ///< finished, but its result does not read (outcome error)
  };
  Kind kind = Kind::kTimeout;
  int number = 0;  ///< kSignal: the signal; kExitStatus: the exit status; else 0

  bool operator==(const WorkerFailureKind&) const = default;
};

/// "timeout", "signal_N", "exit_status_N" or "unreadable_result".
std::string ToString(const WorkerFailureKind& kind);

/// The runner's kind a results.jsonl reason_kind names (ToString's spelling exactly, N a
/// number of at most three digits), or nullopt for any other kind (an episode's own, a derived
/// one).
std::optional<WorkerFailureKind> ParseWorkerFailureKind(const std::string& reason_kind);

/// The category of a failure reason when its episode recorded none (an episode.json or a
/// results.jsonl line from before `reason_kind`): the give-up reason's name where the reason
/// starts with one ("no_feasible_grasp: ..."), the categories above for the texts the episode
/// and runner write, else the reason with every number replaced by '#'. Empty for success.
std::string DeriveReasonKind(const std::string& result, const std::string& reason);

/// `value` as an integer when it is a JSON integer in [lo, hi]. nlohmann's own get<int>() wraps
/// a 64-bit or unsigned one (5000000000 read as 705032704, 2^64 − 1 as −1).
/// @throws std::runtime_error "V is not an integer in [lo, hi]" otherwise (a float, a string, a
/// number outside the range).
long long JsonInteger(const nlohmann::json& value, long long lo, long long hi);

/// Whether `line` records an environmental failure to redo: marked `environmental`, or (a line
/// written before the mark) an `error` whose reason says the disk was full or whose worker was
/// killed by a signal only a user or the system sends (SIGHUP, SIGINT, SIGKILL, SIGTERM, ...).
bool NeedsRedo(const ResultLine& line);

/// Whether a worker's failure message or a signal that ended it are environmental (see
/// NeedsRedo): the messages of ENOSPC, EDQUOT, EROFS and EIO; SIGHUP, SIGINT, SIGQUIT, SIGKILL,
/// SIGTERM, SIGXCPU, SIGXFSZ (a crash's SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL are not).
bool IsEnvironmentalMessage(const std::string& message);
bool IsEnvironmentalSignal(int signal_number);

/// A results.jsonl line that is not a result line, with its 1-based number.
struct BadResultLine {
  int line = 0;
  std::string reason;  ///< why, e.g. "not JSON: ..." or "'result' is not an outcome: 'won'"
  std::string text;    ///< the line as it is in the file
};

/// Everything in a results.jsonl, line by line.
struct ResultsFile {
  std::vector<ResultLine> results;  ///< the result lines, in file order ...
  std::vector<int> line_numbers;    ///< ... their 1-based line numbers ...
  std::vector<std::string> texts;   ///< ... and their text as in the file (without '\n')
  std::vector<BadResultLine> bad;   ///< lines that are not result lines (blank lines skipped)
  std::size_t valid_bytes = 0;      ///< length of the prefix of whole lines
  int torn_line = 0;      ///< number of a trailing fragment without '\n' (a killed writer's), or 0
  std::string torn_text;  ///< that fragment
};

/// Reads `path` line by line (a missing file reads as empty).
/// @throws std::runtime_error naming the path when it exists but cannot be read.
ResultsFile ReadResultsFile(const std::filesystem::path& path);

/// Reads `results.jsonl`. Lines that do not parse are skipped and counted in `*bad_lines`; a
/// trailing fragment without '\n' is ignored and its byte offset returned in `*valid_bytes`
/// (the length of the whole-line prefix). A missing file reads as empty.
std::vector<ResultLine> ReadResults(const std::filesystem::path& path, int* bad_lines = nullptr,
                                    std::size_t* valid_bytes = nullptr);

/// Appends result lines to one file: opened O_APPEND, one write(2) per line.
class ResultAppender {
 public:
  /// Opens (creating) `path`; first truncates it to `valid_bytes` when given, which drops a
  /// half-written last line left by a killed run.
  /// @throws std::runtime_error naming the path when it cannot be opened.
  explicit ResultAppender(const std::filesystem::path& path,
                          std::optional<std::size_t> valid_bytes = std::nullopt);
  ~ResultAppender();
  ResultAppender(const ResultAppender&) = delete;
  ResultAppender& operator=(const ResultAppender&) = delete;

  /// Writes `line.ToJsonLine()` plus '\n' and fsyncs. @throws std::runtime_error on failure.
  void Append(const ResultLine& line);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace vantage::sim
