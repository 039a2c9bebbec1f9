#pragma once
/// @file
/// Randomized clutter campaigns: many (seed, policy) episodes, each in its own worker process so
/// that a crash or a hang costs one result and not the campaign, appended to
/// `DIR/results.jsonl` as they finish, resumable, shardable, summarised.

#include <chrono>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/campaign/results.h"

namespace vantage::sim {

/// An inclusive range of integers written "A..B" (or a single "A").
struct IntRange {
  long long first = 0;
  long long last = 0;
  long long size() const { return last - first + 1; }
};
/// A closed range of reals written "A..B".
struct RealRange {
  double lo = 0.0;
  double hi = 1.0;
};

/// Parses "A..B" / "A" (A ≤ B). @throws std::runtime_error naming `what` and the text.
IntRange ParseIntRange(const std::string& text, const std::string& what);
/// Parses "A..B" with A ≤ B. @throws std::runtime_error naming `what` and the text.
RealRange ParseRealRange(const std::string& text, const std::string& what);
/// Parses "i/n" with 0 ≤ i < n. @throws std::runtime_error.
std::pair<int, int> ParseShard(const std::string& text);

/// What defines a campaign's results (stored in DIR/campaign.json; --resume must match it).
struct CampaignSpec {
  IntRange seeds;
  std::vector<std::string> policies;  ///< as results name them
  /// A policy whose name is not what `vantage episode --policy` takes: name → that argument
  /// (a Python policy: its name → `py:FILE.py:CLASS`). Written to campaign.json only when set.
  std::map<std::string, std::string> policy_sources;
  IntRange objects{4, 10};
  std::optional<RealRange> visible;  ///< target visible-fraction band, if requested
  /// Only targets an oracle knowing the pose could grasp (`vantage episode --graspable`);
  /// written to campaign.json only when set, so older campaigns read as false.
  bool graspable = false;
  int shard_index = 0;
  int shard_count = 1;
  std::vector<std::string> episode_args;  ///< passed to every episode verbatim
  /// The benchmark suite the campaign runs (`--suite`, sim/campaign/suite.h): its name and
  /// version; "" and 0 without one. Written to campaign.json only when set.
  std::string suite;
  int suite_version = 0;
  /// The suite's file (informative: --resume compares the name and version only).
  std::string suite_file;
  /// Scene files run instead of random scenes (a suite of scene files): the item of "seed" i
  /// runs scenes[i] (`--scene`); objects, visible and graspable do not apply. Absolute paths.
  std::vector<std::string> scenes;
  /// The object database every episode gets as `--db` (`vantage campaign --db`); "" the
  /// default. An absolute path; written to campaign.json only when set.
  std::string db;

  /// What `vantage episode --policy` takes for `policy` (its source, else the name itself).
  std::string PolicyArgument(const std::string& policy) const;

  /// Canonical JSON (fixed key order).
  std::string ToJson() const;
  /// @throws std::runtime_error naming the file and field.
  static CampaignSpec FromJson(const std::string& text, const std::string& source);
  /// The first option that differs from `other`, as "--option: here vs there"; empty if none.
  std::string FirstDifference(const CampaignSpec& other) const;
};

/// An exclusive lock on a campaign directory, so that two runs never write one directory at once:
/// a POSIX record lock (fcntl F_SETLK) on all of DIR/.lock, held while the object lives. The
/// kernel drops it when the process ends, even by kill -9, and, unlike an flock, a forked worker
/// does not share it: a worker still between fork and exec (or orphaned and not yet ended) when
/// its campaign is killed does not keep the directory locked. Record locks do not conflict within
/// one process, so the process also keeps a table of the locks it holds and refuses a second on
/// the same directory.
class CampaignLock {
 public:
  /// How long a busy directory is waited for before it is refused: a campaign just killed
  /// (kill -9 returns before the process has ended) or stopping on SIGTERM / SIGINT (its workers
  /// stopped, its run record and summary written) frees it within this.
  static constexpr std::chrono::milliseconds kDefaultWait{2000};

  /// Creates `dir` if needed and locks it, waiting up to `wait` while another process holds it.
  /// @throws std::runtime_error when the directory cannot be written or locked, or another
  ///         process (or an earlier lock of this one) holds the lock (the message names its pid).
  explicit CampaignLock(const std::filesystem::path& dir,
                        std::chrono::milliseconds wait = kDefaultWait);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
  std::pair<unsigned long long, unsigned long long> file_{};  ///< .lock's (device, inode)
};

/// One episode to run.
struct WorkItem {
  long long seed = 0;
  std::string policy;
  int objects = 0;    ///< drawn from the spec's range, fixed by the seed
  std::string scene;  ///< the scene file of a campaign over scene files ("" for random scenes)
};

/// The campaign's items in a fixed order (seed-major, policies in the given order), restricted
/// to this shard: seed ≡ shard_index (mod shard_count), so a seed's policies share a shard.
/// With scene files, seed i is scenes[i]. @throws std::runtime_error for a seed with no scene.
std::vector<WorkItem> PlanItems(const CampaignSpec& spec);

/// How the runner starts and reads one episode.
struct RunnerOptions {
  std::filesystem::path out_dir;
  std::vector<std::string> episode_command;  ///< argv prefix, e.g. {"/usr/bin/vantage", "episode"}
  /// When set, each episode runs in a forked child of this process that calls
  /// `in_process(EpisodeArgv(...))` and exits with its value, instead of exec'ing
  /// episode_command: the executable, its libraries and what the caller loaded before are shared
  /// copy-on-write, so an episode pays no process start. Isolation is the same as with exec (its
  /// own process group, killed with the campaign, a crash or hang ends that child only). The
  /// caller must be single-threaded when RunCampaign starts children.
  std::function<int(const std::vector<std::string>& argv)> in_process;
  /// Called once in this process before the first worker starts, and not at all when nothing is
  /// left to run (a finished campaign resumed); its time counts in the campaign's wall time. With
  /// in_process: what it loads, every forked worker inherits (e.g. the episodes' database
  /// preparation). Must leave the process single-threaded.
  std::function<void()> before_workers;
  /// `--threads T` added to every episode's argv unless its episode_args set --threads (0: not
  /// added; the episode's own default). Threads never change an episode's results.
  int episode_threads = 0;
  int jobs = 1;
  double episode_timeout_s = 600.0;
  bool resume = false;
  /// With resume: move the lines of results.jsonl that AuditResults refuses to
  /// DIR/results.rejected.jsonl and redo their episodes, instead of refusing to run.
  bool repair = false;
  std::ostream* progress = nullptr;  ///< also where notes on repaired lines go  ///< where progress
                                     ///< goes (a bar on a TTY), or nowhere
  bool progress_is_tty = false;
  double progress_every_s = 10.0;  ///< not a TTY: a plain line at most this often (and at the end)
};

struct CampaignReport {
  int planned = 0;
  int skipped = 0;  ///< already in results.jsonl (resume)
  int ran = 0;
  double wall_s = 0.0;
  int redone = 0;   ///< environmental failures of earlier runs taken out to be redone
  int to_redo = 0;  ///< environmental failures of this run, left for the next --resume
  /// SIGINT, SIGTERM or SIGHUP when one stopped the run (its workers were stopped and their
  /// episodes left to --resume; the summary and run record were written); else 0.
  int stopped_by_signal = 0;
};

/// The lines of a results.jsonl sorted by what `--resume` and `campaign merge` do with them.
struct ResultsAudit {
  std::vector<ResultLine> done;         ///< count as done: in the plan, once each, not to redo
  std::vector<std::string> done_texts;  ///< their lines as in the file
  /// Refused: not a result line (garbage, binary, wrong schema), a seed or policy outside the
  /// campaign's plan (this shard's), or a (seed, policy) that an earlier line already holds. When
  /// the copies of a (seed, policy) disagree, every copy is refused (a redo decides).
  std::vector<BadResultLine> refused;
  std::vector<BadResultLine> redo;  ///< environmental failures (NeedsRedo), redone
  int torn_line = 0;                ///< a trailing fragment without '\n' (dropped), or 0
  std::string torn_text;
};

/// Checks every line of `results_path` against the plan of `spec`.
/// @throws std::runtime_error naming the file when it cannot be read.
ResultsAudit AuditResults(const CampaignSpec& spec, const std::filesystem::path& results_path);

/// "FILE: line N: why" for the first refused line, then how many more and their line numbers.
std::string DescribeRefusedLines(const std::filesystem::path& results_path,
                                 const std::vector<BadResultLine>& refused);

/// The argv of one episode: the command prefix, then --seed, --policy, --objects, --visible,
/// --graspable (or, for a scene file, --scene and --policy), --db when the spec names one,
/// --out, --threads (RunnerOptions::episode_threads), then the spec's episode_args.
std::vector<std::string> EpisodeArgv(const CampaignSpec& spec, const RunnerOptions& options,
                                     const WorkItem& item);

/// Reads an episode directory's episode.json into a result line. @throws std::runtime_error.
ResultLine ReadEpisodeResult(const std::filesystem::path& episode_dir, const WorkItem& item);

/// Runs (or resumes) the campaign in `options.out_dir`, then writes summary.json and summary.md.
/// Resuming, results.jsonl is audited first (AuditResults): environmental failures are taken out
/// and redone, a torn last line is dropped (each with a note to `options.progress`); refused lines
/// stop the run before anything is written unless `options.repair`. A worker that fails for an
/// environmental reason (exit status 75, a message of a full disk, a signal from outside) is
/// recorded with `environmental` set. SIGINT, SIGTERM and SIGHUP stop the run: no new worker,
/// running ones are sent SIGTERM (SIGKILL after 3 s) and their episodes left undone, then the run
/// record and the summaries are written and the report says which signal (a signal ignored when
/// the run starts stays ignored).
/// @throws std::runtime_error for an unusable directory, --resume on a directory made with
///         other options (the message names the option that differs), or refused lines.
CampaignReport RunCampaign(const CampaignSpec& spec, const RunnerOptions& options);

/// Merges the results of several campaign directories (e.g. shards) into `out_dir`: their specs
/// must agree but for the shard, and their shards must be of one split (the same n of i/n); every
/// line of each must pass AuditResults against its own spec (else the file, line and reason are
/// named); environmental failures are not merged (they count as missing); a (seed, policy)
/// present in two directories must have the same result. With
/// `require_complete`, every (seed, policy) of the unsharded campaign must be present (else the
/// message counts and names the missing ones and nothing is written).
/// @throws std::runtime_error naming the directory and the conflict.
int MergeCampaigns(const std::vector<std::filesystem::path>& dirs,
                   const std::filesystem::path& out_dir, bool require_complete = false);

/// The campaign spec stored in `dir`/campaign.json. @throws std::runtime_error naming the file.
CampaignSpec ReadCampaignSpec(const std::filesystem::path& dir);

/// The items of `spec` (this shard) that `results` lacks, in plan order (an environmental failure,
/// NeedsRedo, counts as lacking).
std::vector<WorkItem> MissingItems(const CampaignSpec& spec,
                                   const std::vector<ResultLine>& results);

/// One run of RunCampaign on a directory (an invocation, or a resume), appended to
/// DIR/runs.jsonl at its end: the source of the summaries' throughput.
struct RunRecord {
  int ran = 0;                  ///< episodes it ran
  double wall_s = 0.0;          ///< its wall time, start to end
  int jobs = 1;                 ///< its --jobs
  double episode_wall_s = 0.0;  ///< Σ of its episodes' worker wall times
  /// Σ of its episodes' worker CPU times (user + system of the worker and the children it
  /// waited for, from wait4): unlike wall time, independent of what else the machine runs.
  double episode_cpu_s = 0.0;
};

/// DIR/runs.jsonl (empty when missing; lines that do not parse are skipped).
std::vector<RunRecord> ReadRunRecords(const std::filesystem::path& dir);

/// Writes summary.json and summary.md of the results in `dir`. Throughput comes from the
/// runs.jsonl of `timed_dirs`: Σ episodes run / Σ run wall times (a resumed campaign counts all
/// its runs). With several directories (merged shards) that is the rate of one shard process
/// (per machine when each shard has one), and the summaries add Σ of the shards' own rates, the
/// shards' rate together when they run at once. No runs: no throughput.
void WriteSummary(const std::filesystem::path& dir,
                  const std::vector<std::filesystem::path>& timed_dirs);

}  // namespace vantage::sim
