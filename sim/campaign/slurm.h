#pragma once
/// @file
/// Campaigns as Slurm job arrays. `DIR` of a Slurm campaign holds
///   campaign.json            the whole campaign's spec (shard 0/1), as for a local campaign
///   slurm/array.json         the array's task count and the job ids submitted
///   slurm/campaign.sbatch    the array script: task i runs `vantage campaign --shard i/T --resume
///                            --out DIR/shards/shard-i` (many episodes per task, in worker
///                            processes)
///   slurm/task-I.log         each task's output
///   shards/shard-I/          each task's campaign directory
/// and, once every task is done, results.jsonl and the summaries merged from the shards.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "sim/campaign/campaign.h"

namespace vantage::sim {

/// How the array is written and submitted.
struct SlurmOptions {
  std::filesystem::path out_dir;              ///< DIR (made absolute before use)
  std::vector<std::string> campaign_command;  ///< argv prefix, e.g. {"/abs/vantage", "campaign"}
  std::string worker;     ///< exported to the tasks as VANTAGE_CAMPAIGN_WORKER when not empty
  int array_tasks = 0;    ///< T; 0: DefaultArrayTasks (or the stored count when resuming)
  std::string partition;  ///< empty: the cluster's default partition
  int jobs_per_task = 0;  ///< workers per task (and --cpus-per-task); 0: Slurm's
  double episode_timeout_s = 600.0;
  double progress_every_s = 60.0;        ///< the tasks' progress-line interval (their logs)
  std::vector<std::string> sbatch_args;  ///< extra `#SBATCH` options, e.g. "--time=04:00:00"
  bool resume = false;                   ///< resubmit an existing Slurm campaign
};

/// One task's progress, read from its shard directory.
struct ShardStatus {
  int index = 0;
  int planned = 0;
  int done = 0;  ///< distinct planned (seed, policy) pairs in its results.jsonl
  bool complete() const { return done == planned; }
};

/// T when none is given: one task per 25 seeds (at least 1), so that each task runs many
/// episodes (one short episode per array task would spend most of its time in Slurm).
int DefaultArrayTasks(const CampaignSpec& spec);

/// DIR/shards/shard-I.
std::filesystem::path SlurmShardDir(const std::filesystem::path& out_dir, int index);

/// `text` quoted for bash (single quotes; an embedded quote as '\'').
std::string ShellQuote(const std::string& text);

/// `text` quoted for an `#SBATCH` line: in double quotes, with '"', '\\' and '#' (which would
/// start a comment) escaped by a backslash, so that a path with spaces is one argument.
std::string SbatchQuote(const std::string& text);

/// The sbatch script for the tasks `indices` (all of 0..T-1 for a new campaign).
/// `options.array_tasks` must be set. @throws std::runtime_error for an option sbatch cannot take.
std::string SlurmArrayScript(const CampaignSpec& spec, const SlurmOptions& options,
                             const std::vector<int>& indices);

/// Each task's progress (tasks whose shard directory does not exist yet have done = 0).
std::vector<ShardStatus> SlurmShardStatus(const CampaignSpec& spec, const SlurmOptions& options);

/// What PrepareSlurmCampaign decided.
struct SlurmPlan {
  int array_tasks = 0;
  std::vector<int> indices;  ///< the tasks still to run (all of them for a new campaign)
  std::filesystem::path script;
  bool fresh = false;  ///< a new campaign: its files were written by this preparation
};

/// Checks DIR (refused when it already holds a campaign, unless `resume`; with `resume` the stored
/// spec and task count must match, and the message names the option that differs) and the
/// options (the script is built before anything is written, so a refused option writes nothing),
/// writes
/// campaign.json, slurm/array.json and slurm/campaign.sbatch for the tasks not yet complete.
/// @throws std::runtime_error for an unusable directory or options.
SlurmPlan PrepareSlurmCampaign(const CampaignSpec& spec, SlurmOptions& options);

/// Removes what PrepareSlurmCampaign wrote for a fresh campaign (campaign.json, slurm/array.json,
/// slurm/campaign.sbatch, the lock) and the directories it made when they are left empty, so that
/// a submission sbatch refused leaves nothing that would refuse the corrected command.
void UndoSlurmPreparation(const SlurmOptions& options);

/// The full path of `program` found on PATH, or empty.
std::filesystem::path FindOnPath(const std::string& program);

/// Runs `sbatch --parsable SCRIPT` (sbatch found on PATH) and returns the job id; the id is
/// appended to slurm/array.json. @throws std::runtime_error with sbatch's message when it fails.
std::string SubmitSlurmArray(const SlurmPlan& plan, const SlurmOptions& options);

/// The job ids stored in slurm/array.json that `squeue` still lists (queued or running).
std::vector<std::string> ActiveSlurmJobs(const SlurmOptions& options);

/// Polls `squeue` (every 0.5 s for 10 s, then backing off to 30 s) until job `job_id` has left the
/// queue, printing the episodes done across the shards to `progress` (when not null) as they
/// change. @throws std::runtime_error when squeue keeps failing.
void WaitForSlurmJob(const std::string& job_id, const CampaignSpec& spec,
                     const SlurmOptions& options, std::ostream* progress);

/// After the array: every task's shard must be complete (never trust sbatch's or squeue's exit
/// status alone: a drained node leaves the job "done" having run nothing); then the shards are
/// merged into DIR. Returns the number of results merged.
/// @throws std::runtime_error naming each incomplete task and its log.
int MergeSlurmShards(const CampaignSpec& spec, const SlurmOptions& options);

}  // namespace vantage::sim
