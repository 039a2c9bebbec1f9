#pragma once
/// @file
/// Snapshots of a campaign's failures for its report. Campaign episodes run without snapshots
/// (rendering costs time); since an episode is deterministic (same seed and options → same
/// episode.json), a few failing (seed, policy) episodes are re-run afterwards with --snapshots
/// into `DIR/failures/seed-S-P/`, and `DIR/failures/index.json` lists them with their step PNGs
/// and whether the re-run reproduced the recorded result.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "sim/campaign/results.h"

namespace vantage::sim {

/// The failures worth a snapshot, at most `max_episodes`: finished episodes that failed (errors
/// and timeouts are left out: a crash or a hang re-run gives no picture), one per failure kind
/// (FailureKindKey) in turn, the most frequent kind first, each kind's in (seed, policy) order.
std::vector<ResultLine> PickFailures(std::vector<ResultLine> results, int max_episodes);

struct FailureSnapshotOptions {
  int max_episodes = 3;
  /// The episode command prefix, e.g. {"/usr/bin/vantage", "episode"} (exec'd per episode) ...
  std::vector<std::string> episode_command;
  /// ... or, when set, a forked child of this process calls it with that argv (as
  /// RunnerOptions::in_process).
  std::function<int(const std::vector<std::string>& argv)> in_process;
  int threads = 0;  ///< --threads of each re-run unless the campaign's episode args set it
  double episode_timeout_s = 600.0;
  std::ostream* log = nullptr;  ///< one line per episode
};

/// One re-run failure.
struct FailureSnapshot {
  ResultLine recorded;              ///< the campaign's result line
  std::string dir;                  ///< relative to the campaign directory
  std::vector<std::string> images;  ///< step PNGs, relative to the campaign directory
  bool reproduced = false;          ///< the re-run's result equals the recorded one
  std::string note;                 ///< what differed or failed; empty when reproduced
};

/// Re-runs PickFailures(results of `dir`, max_episodes) with --snapshots into
/// `dir`/failures/seed-S-P (one at a time; a directory whose episode.json already reproduces
/// the result and has its PNGs is kept, not re-run), then writes `dir`/failures/index.json
/// atomically (directories of earlier picks that are not picked now are removed). A re-run that
/// fails or times out is listed with its note and no images; the others go on.
/// @throws std::runtime_error when `dir` is not a campaign directory or cannot be written.
std::vector<FailureSnapshot> SnapshotFailures(const std::filesystem::path& dir,
                                              const FailureSnapshotOptions& options);

}  // namespace vantage::sim
