#pragma once
// `vantage episode`'s options as a value, and the episode they ask for: what the command line
// and the Python package (python/) share, so that both give the same episode.json.

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "planner/decision/policy.h"
#include "python/bridge/python_policy.h"
#include "sim/episode/episode.h"

namespace vantage::tools {

/// Every option of `vantage episode` (see AddEpisodeCommand for each one's meaning).
struct EpisodeArgs {
  std::string scene;  ///< a scene YAML file, or empty with seed ≥ 0
  long long seed = -1;
  int objects = 5;
  std::string visible;  ///< "A..B" or empty
  bool graspable = false;
  std::string policy = "greedy";  ///< planner::PolicyNames() or `py:FILE.py:CLASS`
  std::string params;
  std::string out;
  std::string db;
  std::string preset = "pr2";
  bool snapshots = false;
  bool clouds = false;
  bool plots = false;
  int max_observations = 0;
  int threads = 2;
  double settle_timeout_s = 0.0;
  std::vector<std::string> ablations;
};

/// Makes the policy of one episode, with what the episode knows beyond the PolicyContext.
using PolicyFactory = python::PolicyFactory;

/// Runs the episode `args` describe, as `vantage episode` does (database and PR2 loaded once per
/// process and kept), and returns its summary. `policy`, when set, replaces args.policy (a policy
/// object of the Python package); a `py:` args.policy is loaded before anything else, so that a
/// missing file or class fails at once.
/// @throws std::runtime_error for bad input, naming the option or file.
sim::EpisodeSummary RunEpisodeArgs(const EpisodeArgs& args, std::ostream* log,
                                   const PolicyFactory& policy = {});

}  // namespace vantage::tools
