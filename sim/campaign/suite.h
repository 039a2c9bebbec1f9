#pragma once
/// @file
/// Benchmark suites: named, versioned scene sets (`assets/suites/NAME.yaml`) that
/// `vantage campaign --suite NAME` runs, so that every user measures the same thing. A suite
/// is either random clutter (seeds, object counts, a visible band, graspable targets) or a list
/// of scene files; it also names the policies it compares by default.
///
/// File format (YAML, every key checked; unknown keys are errors):
///
///     suite: occluded          # must equal the file's stem
///     version: 1               # bump whenever the scenes it stands for change
///     description: "..."
///     seeds: 0..199            # the dev seeds (random suites)
///     objects: 4..10
///     visible: 0.2..0.7        # optional
///     graspable: true          # optional, default false
///     policies: [greedy, bfs]
///
/// or, instead of seeds/objects/visible/graspable, `scenes: [FILE, ...]` (paths relative to the
/// suite file); a campaign numbers those scenes 0..N−1 and runs scene i as its "seed" i.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/campaign/campaign.h"

namespace vantage::sim {

struct Suite {
  std::string name;
  int version = 0;
  std::string description;
  std::filesystem::path file;  ///< where it was read from
  /// Random clutter: the dev seeds and the scene options.
  IntRange seeds{0, 0};
  IntRange objects{4, 10};
  std::optional<RealRange> visible;
  bool graspable = false;
  /// Scene files (absolute paths) instead of random scenes; empty for random clutter.
  std::vector<std::filesystem::path> scenes;
  std::vector<std::string> policies;
};

/// The folder of the project's suites: $VANTAGE_SUITES when set, else the checkout's
/// assets/suites.
std::filesystem::path DefaultSuiteDir();

/// The names of the suites in `dir` (the stems of its *.yaml files), sorted.
std::vector<std::string> SuiteNames(const std::filesystem::path& dir = DefaultSuiteDir());

/// Reads a suite file. @throws std::runtime_error "FILE:LINE: field: what is wrong" for
///         malformed YAML, unknown or missing keys, a name other than the file's stem, a
///         version below 1, bad ranges, an unknown policy, a band no scene can meet
///         (CheckVisibleBand), scene files that do not load, or both seeds and scenes.
Suite LoadSuite(const std::filesystem::path& file);

/// `name_or_path`: a suite name (a file NAME.yaml in DefaultSuiteDir()), or a path to a suite
/// file (it contains a '/' or ends in .yaml). @throws std::runtime_error naming the known
/// suites when there is no such name, or as LoadSuite.
Suite FindSuite(const std::string& name_or_path);

/// The campaign a suite stands for: its seeds (or scenes), options and policies, and its name
/// and version (recorded in campaign.json).
CampaignSpec SuiteCampaign(const Suite& suite);

}  // namespace vantage::sim
