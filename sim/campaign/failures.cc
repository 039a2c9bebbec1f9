#include "sim/campaign/failures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "common/atomic_file.h"
#include "sim/campaign/campaign.h"
#include "sim/campaign/process.h"
#include "sim/campaign/summary.h"

namespace vantage::sim {
namespace {

using Clock = std::chrono::steady_clock;

std::string Name(const ResultLine& r) { return "seed-" + std::to_string(r.seed) + "-" + r.policy; }

// step_K.png of an episode directory in step order, relative to `root`.
std::vector<std::string> StepImages(const std::filesystem::path& episode_dir,
                                    const std::filesystem::path& root) {
  std::vector<std::pair<int, std::string>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(episode_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("step_", 0) != 0 || entry.path().extension() != ".png") continue;
    try {
      found.emplace_back(std::stoi(name.substr(5)),
                         std::filesystem::relative(entry.path(), root).string());
    } catch (const std::exception&) {
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> images;
  for (auto& [k, path] : found) images.push_back(std::move(path));
  return images;
}

// Runs one episode to its end (or kills its process group after the timeout). Returns "" when
// it exited 0, else what happened.
std::string RunOne(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                   const FailureSnapshotOptions& options) {
  ChildOptions child;
  child.output_file = dir / "worker.log";
  child.own_group = true;
  const pid_t pid = options.in_process
                        ? StartChild(child, [&options, &argv] { return options.in_process(argv); })
                        : SpawnProcess(argv, child);
  const auto start = Clock::now();
  int status = 0;
  for (;;) {
    const pid_t got = ::waitpid(pid, &status, WNOHANG);
    if (got == pid) break;
    if (std::chrono::duration<double>(Clock::now() - start).count() > options.episode_timeout_s) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return "the re-run exceeded the timeout of " + std::to_string(options.episode_timeout_s) +
             " s";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFSIGNALED(status))
    return "the re-run was killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    return "the re-run exited with status " + std::to_string(WEXITSTATUS(status)) + " (see " +
           (dir / "worker.log").string() + ")";
  }
  return "";
}

}  // namespace

std::vector<ResultLine> PickFailures(std::vector<ResultLine> results, int max_episodes) {
  std::sort(results.begin(), results.end(), [](const ResultLine& a, const ResultLine& b) {
    return std::tie(a.seed, a.policy) < std::tie(b.seed, b.policy);
  });
  std::map<std::string, std::vector<ResultLine>> by_kind;
  for (const ResultLine& r : results) {
    if (r.result == "success" || r.result == "error" || r.result == "timeout") continue;
    by_kind[FailureKindKey(r)].push_back(r);
  }
  std::vector<const std::vector<ResultLine>*> kinds;
  for (const auto& [key, lines] : by_kind) kinds.push_back(&lines);
  std::stable_sort(kinds.begin(), kinds.end(),
                   [](const auto* a, const auto* b) { return a->size() > b->size(); });
  std::vector<ResultLine> picked;
  for (std::size_t round = 0; static_cast<int>(picked.size()) < max_episodes; ++round) {
    bool any = false;
    for (const auto* lines : kinds) {
      if (round >= lines->size() || static_cast<int>(picked.size()) >= max_episodes) continue;
      picked.push_back((*lines)[round]);
      any = true;
    }
    if (!any) break;
  }
  return picked;
}

std::vector<FailureSnapshot> SnapshotFailures(const std::filesystem::path& dir,
                                              const FailureSnapshotOptions& options) {
  const CampaignSpec spec = ReadCampaignSpec(dir);
  CampaignSpec unsharded = spec;  // a merged or sharded directory: every seed's item
  unsharded.shard_index = 0;
  unsharded.shard_count = 1;
  std::map<std::string, WorkItem> items;
  for (const WorkItem& item : PlanItems(unsharded)) {
    items[std::to_string(item.seed) + "/" + item.policy] = item;
  }
  const std::filesystem::path root = dir / "failures";
  std::error_code ec;
  std::filesystem::create_directories(root, ec);
  if (ec || ::access(root.c_str(), W_OK) != 0) {
    throw std::runtime_error("cannot write to " + root.string() +
                             (ec ? ": " + ec.message() : std::string(": not writable")));
  }
  const std::vector<ResultLine> picked =
      PickFailures(ReadResults(dir / "results.jsonl"), options.max_episodes);
  std::set<std::string> keep;
  std::vector<FailureSnapshot> snapshots;
  for (const ResultLine& recorded : picked) {
    FailureSnapshot shot;
    shot.recorded = recorded;
    const std::filesystem::path episode_dir = root / Name(recorded);
    shot.dir = std::filesystem::relative(episode_dir, dir).string();
    keep.insert(Name(recorded));
    const auto item_it = items.find(std::to_string(recorded.seed) + "/" + recorded.policy);
    if (item_it == items.end()) {
      shot.note = "not an item of the campaign's plan";
      snapshots.push_back(std::move(shot));
      continue;
    }
    const WorkItem& item = item_it->second;
    // Kept from an earlier report when it reproduces the result and has its pictures.
    bool cached = false;
    if (std::filesystem::exists(episode_dir / "episode.json")) {
      try {
        cached = ReadEpisodeResult(episode_dir, item).SameResult(recorded) &&
                 !StepImages(episode_dir, dir).empty();
      } catch (const std::runtime_error&) {
        cached = false;
      }
    }
    if (!cached) {
      std::filesystem::remove_all(episode_dir);
      std::filesystem::create_directories(episode_dir);
      RunnerOptions runner;
      runner.out_dir = dir;
      runner.episode_command = options.episode_command;
      runner.episode_threads = options.threads;
      std::vector<std::string> argv = EpisodeArgv(spec, runner, item);
      const auto out = std::find(argv.begin(), argv.end(), "--out");
      if (out != argv.end() && out + 1 != argv.end()) *(out + 1) = episode_dir.string();
      argv.push_back("--snapshots");
      if (options.log != nullptr) {
        *options.log << "re-running " << Name(recorded) << " (" << recorded.result
                     << ") with snapshots into " << episode_dir.string() << "\n"
                     << std::flush;
      }
      shot.note = RunOne(argv, episode_dir, options);
    }
    shot.images = StepImages(episode_dir, dir);
    if (shot.note.empty()) {
      try {
        const ResultLine rerun = ReadEpisodeResult(episode_dir, item);
        shot.reproduced = rerun.SameResult(recorded);
        if (!shot.reproduced) {
          shot.note = "the re-run (this build) gave " + rerun.result +
                      (rerun.reason.empty() ? "" : " (" + rerun.reason + ")") + ", observations " +
                      std::to_string(rerun.observations) + "; the campaign recorded " +
                      recorded.result;
        }
      } catch (const std::runtime_error& e) {
        shot.note = std::string("the re-run's result is unreadable: ") + e.what();
      }
    }
    snapshots.push_back(std::move(shot));
  }
  // Pictures of earlier picks that are not picked now.
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (entry.is_directory() && keep.count(entry.path().filename().string()) == 0 &&
        entry.path().filename().string().rfind("seed-", 0) == 0) {
      std::filesystem::remove_all(entry.path());
    }
  }
  nlohmann::ordered_json index;
  index["schema"] = "vantage.failures/1";
  index["episodes"] = nlohmann::ordered_json::array();
  for (const FailureSnapshot& s : snapshots) {
    index["episodes"].push_back({{"seed", s.recorded.seed},
                                 {"policy", s.recorded.policy},
                                 {"result", s.recorded.result},
                                 {"reason", s.recorded.reason},
                                 {"kind", FailureKindKey(s.recorded)},
                                 {"target_class", s.recorded.target_class},
                                 {"dir", s.dir},
                                 {"images", s.images},
                                 {"reproduced", s.reproduced},
                                 {"note", s.note}});
  }
  common::WriteFileAtomically(root / "index.json", index.dump(2) + "\n");
  return snapshots;
}

}  // namespace vantage::sim
