#include "sim/campaign/campaign.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/atomic_file.h"
#include "common/random.h"
#include "sim/campaign/process.h"
#include "sim/campaign/summary.h"

namespace vantage::sim {
namespace {

using Clock = std::chrono::steady_clock;

long long ParseInteger(const std::string& text, const std::string& what, const std::string& all) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::runtime_error(what + ": '" + all + "' is not an integer or a range A..B");
  }
  return v;
}

double ParseReal(const std::string& text, const std::string& what, const std::string& all) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) {
    throw std::runtime_error(what + ": '" + all + "' is not a range A..B of numbers");
  }
  return v;
}

std::string ItemKey(long long seed, const std::string& policy) {
  return std::to_string(seed) + "/" + policy;
}

std::filesystem::path EpisodeDir(const std::filesystem::path& out, const WorkItem& item) {
  return out / "episodes" / ("seed-" + std::to_string(item.seed) + "-" + item.policy);
}

std::string LastLine(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

struct Running {
  pid_t pid = -1;
  WorkItem item;
  Clock::time_point start;
  std::filesystem::path dir;
};

// "42 s", "3 min 05 s", "2 h 07 min".
std::string Duration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char text[64];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  }
  return text;
}

class Progress {
 public:
  /// `done`: the results already there (a resumed campaign's), counted from the start.
  Progress(std::ostream* out, bool tty, double every_s, int total,
           const std::vector<ResultLine>& done)
      : out_(out), tty_(tty), every_s_(every_s), total_(total), start_(Clock::now()) {
    for (const ResultLine& r : done) Count(r);
  }

  void Record(const ResultLine& r) {
    Count(r);
    ++ran_;
    Print(false);
  }

  void Finish() {
    if (!tty_ && printed_done_ == done_) return;  // the last line already says it
    Print(true);
  }

  /// Not a TTY: a line when the interval has passed even though nothing finished, so that a log
  /// shows the campaign is alive.
  void Tick() {
    if (tty_ || out_ == nullptr) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (elapsed - last_print_s_ >= every_s_) Print(false);
  }

 private:
  void Print(bool final_line) {
    if (out_ == nullptr) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!tty_ && !final_line && elapsed - last_print_s_ < every_s_ && done_ != total_) return;
    last_print_s_ = elapsed;
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(0);
    const int width = 24;
    const int filled = total_ > 0 ? width * done_ / total_ : width;
    if (tty_) line << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] ";
    printed_done_ = done_;
    line << done_ << "/" << total_;
    for (const auto& [policy, sn] : per_policy_) {
      line << "  " << policy << " " << 100.0 * sn.first / std::max(1, sn.second) << "%";
    }
    if (ran_ > 0 && done_ < total_) line << "  ETA " << Duration(elapsed / ran_ * (total_ - done_));
    // On a TTY the line is redrawn in place; ESC[K clears what a longer previous line left.
    *out_ << line.str() << (tty_ ? "\x1b[K" : "") << (tty_ && !final_line ? "" : "\n")
          << std::flush;
  }

  std::ostream* out_;
  bool tty_;
  double every_s_;
  int total_;
  int done_ = 0;
  int ran_ = 0;
  Clock::time_point start_;
  double last_print_s_ = -1e9;
  std::map<std::string, std::pair<int, int>> per_policy_;
  int printed_done_ = -1;

  void Count(const ResultLine& r) {
    ++done_;
    auto& [succ, n] = per_policy_[r.policy];
    ++n;
    if (r.result == "success") ++succ;
  }
};

}  // namespace

CampaignLock::CampaignLock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0) {
    throw std::runtime_error("cannot write to campaign directory " + dir.string() +
                             (ec ? ": " + ec.message() : std::string(": not writable")));
  }
  const std::filesystem::path path = dir / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot write to campaign directory " + dir.string() + ": " +
                             std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = ReadTextFile(path);
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(dir.string() + " is in use by another vantage campaign" +
                             (holder.empty() ? std::string() : " (pid " + holder + ")") +
                             "; wait for it to finish or stop it first");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) < 0) {
    // The pid is only for the message of a refused second run; the lock itself holds.
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) ::close(fd_);
}

IntRange ParseIntRange(const std::string& text, const std::string& what) {
  const std::size_t dots = text.find("..");
  IntRange r;
  if (dots == std::string::npos) {
    r.first = r.last = ParseInteger(text, what, text);
  } else {
    r.first = ParseInteger(text.substr(0, dots), what, text);
    r.last = ParseInteger(text.substr(dots + 2), what, text);
  }
  if (r.last < r.first) {
    throw std::runtime_error(what + ": '" + text + "' is empty (B < A)");
  }
  return r;
}

RealRange ParseRealRange(const std::string& text, const std::string& what) {
  const std::size_t dots = text.find("..");
  if (dots == std::string::npos) {
    throw std::runtime_error(what + ": '" + text + "' is not a range A..B");
  }
  RealRange r{ParseReal(text.substr(0, dots), what, text),
              ParseReal(text.substr(dots + 2), what, text)};
  if (!(r.lo <= r.hi)) throw std::runtime_error(what + ": '" + text + "' is empty (B < A)");
  return r;
}

std::pair<int, int> ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::runtime_error("--shard: '" + text + "' is not of the form i/n");
  }
  const long long i = ParseInteger(text.substr(0, slash), "--shard", text);
  const long long n = ParseInteger(text.substr(slash + 1), "--shard", text);
  if (n < 1 || i < 0 || i >= n) {
    throw std::runtime_error("--shard: '" + text + "' needs 0 ≤ i < n");
  }
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::string CampaignSpec::ToJson() const {
  nlohmann::ordered_json j;
  j["schema"] = "vantage.campaign/1";
  j["seeds"] = {seeds.first, seeds.last};
  j["policies"] = policies;
  j["objects"] = {objects.first, objects.last};
  j["visible"] =
      visible ? nlohmann::ordered_json{visible->lo, visible->hi} : nlohmann::ordered_json(nullptr);
  if (graspable) j["graspable"] = true;
  j["shard"] = {shard_index, shard_count};
  j["episode_args"] = episode_args;
  return j.dump(2) + "\n";
}

CampaignSpec CampaignSpec::FromJson(const std::string& text, const std::string& source) {
  CampaignSpec s;
  std::string field = "(document)";
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    field = "schema";
    if (j.at("schema").get<std::string>() != "vantage.campaign/1") {
      throw std::runtime_error("unsupported schema");
    }
    field = "seeds";
    s.seeds = {j.at("seeds").at(0).get<long long>(), j.at("seeds").at(1).get<long long>()};
    field = "policies";
    s.policies = j.at("policies").get<std::vector<std::string>>();
    field = "objects";
    s.objects = {j.at("objects").at(0).get<long long>(), j.at("objects").at(1).get<long long>()};
    field = "visible";
    if (!j.at("visible").is_null()) {
      s.visible =
          RealRange{j.at("visible").at(0).get<double>(), j.at("visible").at(1).get<double>()};
    }
    field = "graspable";
    s.graspable = j.contains("graspable") && j.at("graspable").get<bool>();
    field = "shard";
    s.shard_index = j.at("shard").at(0).get<int>();
    s.shard_count = j.at("shard").at(1).get<int>();
    field = "episode_args";
    s.episode_args = j.at("episode_args").get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": field '" + field + "': " + e.what());
  }
  return s;
}

std::string CampaignSpec::FirstDifference(const CampaignSpec& o) const {
  auto range = [](const IntRange& r) {
    return std::to_string(r.first) + ".." + std::to_string(r.last);
  };
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
  };
  auto band = [](const std::optional<RealRange>& r) {
    if (!r) return std::string("(none)");
    std::ostringstream s;
    s << r->lo << ".." << r->hi;
    return s.str();
  };
  if (seeds.first != o.seeds.first || seeds.last != o.seeds.last) {
    return "--seeds: " + range(seeds) + " vs " + range(o.seeds);
  }
  if (policies != o.policies) return "--policies: " + join(policies) + " vs " + join(o.policies);
  if (objects.first != o.objects.first || objects.last != o.objects.last) {
    return "--objects: " + range(objects) + " vs " + range(o.objects);
  }
  if (band(visible) != band(o.visible))
    return "--visible: " + band(visible) + " vs " + band(o.visible);
  if (graspable != o.graspable) {
    return std::string("--graspable: ") + (graspable ? "on" : "off") + " vs " +
           (o.graspable ? "on" : "off");
  }
  if (shard_index != o.shard_index || shard_count != o.shard_count) {
    return "--shard: " + std::to_string(shard_index) + "/" + std::to_string(shard_count) + " vs " +
           std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
  }
  if (episode_args != o.episode_args) {
    return "episode options: '" + join(episode_args) + "' vs '" + join(o.episode_args) + "'";
  }
  return "";
}

std::vector<WorkItem> PlanItems(const CampaignSpec& spec) {
  std::vector<WorkItem> items;
  for (long long seed = spec.seeds.first; seed <= spec.seeds.last; ++seed) {
    const long long mod = ((seed % spec.shard_count) + spec.shard_count) % spec.shard_count;
    if (mod != spec.shard_index) continue;
    const auto span = static_cast<std::uint64_t>(spec.objects.size());
    const int objects = static_cast<int>(
        spec.objects.first +
        static_cast<long long>(common::SplitMix64(static_cast<std::uint64_t>(seed)) % span));
    for (const std::string& policy : spec.policies) items.push_back({seed, policy, objects});
  }
  return items;
}

std::vector<std::string> EpisodeArgv(const CampaignSpec& spec, const RunnerOptions& options,
                                     const WorkItem& item) {
  std::vector<std::string> argv = options.episode_command;
  argv.insert(argv.end(), {"--seed", std::to_string(item.seed), "--policy", item.policy,
                           "--objects", std::to_string(item.objects)});
  if (spec.visible) {
    std::ostringstream band;
    band << spec.visible->lo << ".." << spec.visible->hi;
    argv.insert(argv.end(), {"--visible", band.str()});
  }
  if (spec.graspable) argv.push_back("--graspable");
  argv.insert(argv.end(), {"--out", EpisodeDir(options.out_dir, item).string()});
  const bool threads_given = std::any_of(
      spec.episode_args.begin(), spec.episode_args.end(),
      [](const std::string& a) { return a == "--threads" || a.rfind("--threads=", 0) == 0; });
  if (options.episode_threads > 0 && !threads_given) {
    argv.insert(argv.end(), {"--threads", std::to_string(options.episode_threads)});
  }
  argv.insert(argv.end(), spec.episode_args.begin(), spec.episode_args.end());
  return argv;
}

ResultLine ReadEpisodeResult(const std::filesystem::path& episode_dir, const WorkItem& item) {
  const std::filesystem::path path = episode_dir / "episode.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadTextFile(path));
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  ResultLine r;
  r.seed = item.seed;
  r.policy = item.policy;
  r.objects = item.objects;
  try {
    r.result = j.at("result").at("outcome").get<std::string>();
    r.reason = j.at("result").value("reason", "");
    r.reason_kind = j.at("result").value("reason_kind", "");
    if (r.reason_kind.empty()) r.reason_kind = DeriveReasonKind(r.result, r.reason);
    r.observations = j.at("totals").at("observations").get<int>();
    r.cost = j.at("totals").at("cost").at("total").get<double>();
    r.robot_time_s = j.at("totals").value("robot_time_s", 0.0);
    if (j.contains("truth") && j["truth"].contains("visible_fraction")) {
      r.visible_fraction = j["truth"]["visible_fraction"].get<double>();
    }
    if (j.contains("truth") && j["truth"].contains("class")) {
      r.target_class = j["truth"]["class"].get<std::string>();
    }
    if (j.contains("truth") && j["truth"].contains("oracle_graspable")) {
      r.oracle_graspable = j["truth"]["oracle_graspable"].get<bool>() ? 1 : 0;
    }
    if (j.contains("inputs") && j["inputs"].contains("objects")) {
      r.objects = j["inputs"]["objects"].get<int>();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  return r;
}

std::vector<RunRecord> ReadRunRecords(const std::filesystem::path& dir) {
  std::vector<RunRecord> runs;
  std::ifstream in(dir / "runs.jsonl");
  for (std::string line; std::getline(in, line);) {
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      runs.push_back({j.at("ran").get<int>(), j.at("wall_s").get<double>(), j.at("jobs").get<int>(),
                      j.value("episode_wall_s", 0.0), j.value("episode_cpu_s", 0.0)});
    } catch (const std::exception&) {
      // A torn line of a killed run: that run reported nothing.
    }
  }
  return runs;
}

void WriteSummary(const std::filesystem::path& dir,
                  const std::vector<std::filesystem::path>& timed_dirs) {
  const std::vector<ResultLine> results = ReadResults(dir / "results.jsonl");
  SummaryOptions options;
  options.jobs = 0;
  double wall_s = 0.0;
  int episodes = 0, timed = 0;
  for (const std::filesystem::path& timed_dir : timed_dirs) {
    double dir_wall_s = 0.0;
    int dir_episodes = 0;
    for (const RunRecord& run : ReadRunRecords(timed_dir)) {
      dir_wall_s += run.wall_s;
      dir_episodes += run.ran;
      options.jobs = std::max(options.jobs, run.jobs);
      options.episode_wall_s += run.episode_wall_s;
      options.episode_cpu_s += run.episode_cpu_s;
    }
    if (dir_wall_s <= 0.0) continue;
    ++timed;
    wall_s += dir_wall_s;
    episodes += dir_episodes;
    options.aggregate_episodes_per_hour += dir_episodes / (dir_wall_s / 3600.0);
  }
  options.wall_hours = wall_s / 3600.0;
  options.timed_episodes = episodes;
  options.jobs = std::max(1, options.jobs);
  if (timed_dirs.size() > 1) options.shards = timed;
  common::WriteFileAtomically(dir / "summary.json", SummaryJson(results, options));
  common::WriteFileAtomically(dir / "summary.md", SummaryMarkdown(results, options));
}

CampaignReport RunCampaign(const CampaignSpec& spec, const RunnerOptions& options) {
  const auto t0 = Clock::now();
  if (options.episode_command.empty()) throw std::runtime_error("no episode command");
  if (options.jobs < 1) throw std::runtime_error("--jobs must be at least 1");
  const std::filesystem::path& out = options.out_dir;
  const CampaignLock lock(out);
  std::filesystem::create_directories(out / "episodes");
  const std::filesystem::path spec_path = out / "campaign.json";
  const std::filesystem::path results_path = out / "results.jsonl";
  if (std::filesystem::exists(spec_path)) {
    if (!options.resume) {
      throw std::runtime_error(out.string() +
                               " already holds a campaign; pass --resume to continue it or "
                               "choose another --out");
    }
    const CampaignSpec stored = CampaignSpec::FromJson(ReadTextFile(spec_path), spec_path.string());
    const std::string diff = spec.FirstDifference(stored);
    if (!diff.empty()) {
      throw std::runtime_error("--resume: " + out.string() + " was made with other options; " +
                               diff + " (this run vs the stored campaign.json)");
    }
  } else {
    common::WriteFileAtomically(spec_path, spec.ToJson());
  }

  // What is done already. Lines that do not parse (a torn write) are rewritten away.
  int bad_lines = 0;
  std::size_t valid_bytes = 0;
  std::vector<ResultLine> existing = ReadResults(results_path, &bad_lines, &valid_bytes);
  std::set<std::string> done;
  for (const ResultLine& r : existing) done.insert(ItemKey(r.seed, r.policy));
  if (bad_lines > 0) {
    std::string text;
    for (const ResultLine& r : existing) text += r.ToJsonLine() + "\n";
    common::WriteFileAtomically(results_path, text);
    valid_bytes = text.size();
  }
  ResultAppender appender(results_path, valid_bytes);

  const std::vector<WorkItem> items = PlanItems(spec);
  std::vector<WorkItem> todo;
  std::set<std::string> planned;
  for (const WorkItem& item : items) {
    planned.insert(ItemKey(item.seed, item.policy));
    if (done.count(ItemKey(item.seed, item.policy)) == 0) todo.push_back(item);
  }
  std::vector<ResultLine> done_results;
  for (const ResultLine& r : existing) {
    if (planned.erase(ItemKey(r.seed, r.policy)) != 0) done_results.push_back(r);
  }
  CampaignReport report;
  report.planned = static_cast<int>(items.size());
  report.skipped = report.planned - static_cast<int>(todo.size());
  Progress progress(options.progress, options.progress_is_tty, options.progress_every_s,
                    report.planned, done_results);

  if (!todo.empty() && options.before_workers) options.before_workers();
  std::vector<Running> running;
  std::size_t next = 0;
  double episode_wall_s = 0.0, episode_cpu_s = 0.0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < options.jobs) {
      Running r;
      r.item = todo[next++];
      r.dir = EpisodeDir(out, r.item);
      std::filesystem::remove_all(r.dir);
      std::filesystem::create_directories(r.dir);
      r.start = Clock::now();
      ChildOptions child;
      child.output_file = r.dir / "worker.log";
      child.own_group = true;
      const std::vector<std::string> argv = EpisodeArgv(spec, options, r.item);
      r.pid = options.in_process
                  ? StartChild(child, [&options, &argv] { return options.in_process(argv); })
                  : SpawnProcess(argv, child);
      running.push_back(std::move(r));
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      struct rusage usage {};
      const pid_t got = ::wait4(it->pid, &status, WNOHANG, &usage);
      const double elapsed = std::chrono::duration<double>(Clock::now() - it->start).count();
      ResultLine line;
      line.seed = it->item.seed;
      line.policy = it->item.policy;
      line.objects = it->item.objects;
      if (got == 0 && elapsed <= options.episode_timeout_s) {
        ++it;
        continue;
      }
      if (got == 0) {  // over time: kill the worker's whole process group
        ::kill(-it->pid, SIGKILL);
        ::wait4(it->pid, &status, 0, &usage);
        line.result = "timeout";
        std::ostringstream reason;
        reason << "worker exceeded the episode timeout of " << options.episode_timeout_s << " s";
        line.reason = reason.str();
        line.reason_kind = "timeout";
      } else if (WIFSIGNALED(status)) {
        line.result = "error";
        line.reason = std::string("worker killed by signal ") + std::to_string(WTERMSIG(status)) +
                      " (" + ::strsignal(WTERMSIG(status)) + ")";
        line.reason_kind = "signal_" + std::to_string(WTERMSIG(status));
      } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
        line.result = "error";
        line.reason = "worker exited with status " + std::to_string(WEXITSTATUS(status)) + ": " +
                      LastLine(it->dir / "worker.log");
        line.reason_kind = "exit_status_" + std::to_string(WEXITSTATUS(status));
      } else {
        try {
          const double wall = line.wall_s;
          line = ReadEpisodeResult(it->dir, it->item);
          line.wall_s = wall;
        } catch (const std::runtime_error& e) {
          line.result = "error";
          line.reason = std::string("worker finished but its result is unreadable: ") + e.what();
          line.reason_kind = "unreadable_result";
        }
      }
      line.wall_s = elapsed;
      episode_wall_s += elapsed;
      episode_cpu_s += static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      appender.Append(line);
      progress.Record(line);
      ++report.ran;
      it = running.erase(it);
      reaped = true;
    }
    if (!reaped) {
      progress.Tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  progress.Finish();
  report.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (report.ran > 0) {
    nlohmann::ordered_json run;
    run["ran"] = report.ran;
    run["wall_s"] = report.wall_s;
    run["jobs"] = options.jobs;
    run["episode_wall_s"] = episode_wall_s;
    run["episode_cpu_s"] = episode_cpu_s;
    const std::string line = run.dump() + "\n";
    std::ofstream(out / "runs.jsonl", std::ios::app) << line;
  }
  WriteSummary(out, {out});
  return report;
}

CampaignSpec ReadCampaignSpec(const std::filesystem::path& dir) {
  const std::filesystem::path spec_path = dir / "campaign.json";
  if (!std::filesystem::is_regular_file(spec_path)) {
    throw std::runtime_error(dir.string() + " is not a campaign directory (no campaign.json)");
  }
  return CampaignSpec::FromJson(ReadTextFile(spec_path), spec_path.string());
}

std::vector<WorkItem> MissingItems(const CampaignSpec& spec,
                                   const std::vector<ResultLine>& results) {
  std::set<std::string> done;
  for (const ResultLine& r : results) done.insert(ItemKey(r.seed, r.policy));
  std::vector<WorkItem> missing;
  for (const WorkItem& item : PlanItems(spec)) {
    if (done.count(ItemKey(item.seed, item.policy)) == 0) missing.push_back(item);
  }
  return missing;
}

int MergeCampaigns(const std::vector<std::filesystem::path>& dirs,
                   const std::filesystem::path& out_dir, bool require_complete) {
  if (dirs.empty()) throw std::runtime_error("campaign merge: no directories given");
  std::optional<CampaignSpec> merged_spec;
  std::map<std::string, ResultLine> merged;
  for (const std::filesystem::path& dir : dirs) {
    CampaignSpec spec = ReadCampaignSpec(dir);
    spec.shard_index = 0;
    spec.shard_count = 1;
    if (!merged_spec) {
      merged_spec = spec;
    } else if (const std::string diff = spec.FirstDifference(*merged_spec); !diff.empty()) {
      throw std::runtime_error("campaign merge: " + dir.string() +
                               " was made with other options: " + diff);
    }
    for (const ResultLine& r : ReadResults(dir / "results.jsonl")) {
      const std::string key = ItemKey(r.seed, r.policy);
      const auto [it, inserted] = merged.emplace(key, r);
      if (!inserted && !it->second.SameResult(r)) {
        throw std::runtime_error("campaign merge: " + key + " has different results in " +
                                 dir.string() + " and an earlier directory");
      }
    }
  }
  std::vector<ResultLine> all;
  for (const auto& [key, r] : merged) all.push_back(r);
  const std::vector<std::string>& order = merged_spec->policies;
  auto rank = [&order](const std::string& policy) {
    return std::find(order.begin(), order.end(), policy) - order.begin();
  };
  std::sort(all.begin(), all.end(), [&rank](const ResultLine& a, const ResultLine& b) {
    return a.seed != b.seed ? a.seed < b.seed : rank(a.policy) < rank(b.policy);
  });
  if (require_complete) {
    const std::vector<WorkItem> missing = MissingItems(*merged_spec, all);
    if (!missing.empty()) {
      std::string names;
      for (std::size_t i = 0; i < missing.size() && i < 5; ++i) {
        names += (i == 0 ? "" : ", ") + ItemKey(missing[i].seed, missing[i].policy);
      }
      throw std::runtime_error("campaign merge: " + std::to_string(missing.size()) + " of " +
                               std::to_string(PlanItems(*merged_spec).size()) +
                               " (seed/policy) results are missing (" + names +
                               (missing.size() > 5 ? ", ..." : "") +
                               "): is a shard directory missing or unfinished?");
    }
  }
  if (std::filesystem::exists(out_dir / "campaign.json")) {
    const std::string diff = merged_spec->FirstDifference(ReadCampaignSpec(out_dir));
    if (!diff.empty()) {
      throw std::runtime_error("campaign merge: " + out_dir.string() +
                               " holds another campaign: " + diff);
    }
  }
  const CampaignLock lock(out_dir);
  common::WriteFileAtomically(out_dir / "campaign.json", merged_spec->ToJson());
  std::string text;
  for (const ResultLine& r : all) text += r.ToJsonLine() + "\n";
  common::WriteFileAtomically(out_dir / "results.jsonl", text);
  WriteSummary(out_dir, dirs);
  return static_cast<int>(merged.size());
}

}  // namespace vantage::sim
