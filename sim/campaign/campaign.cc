#include "sim/campaign/campaign.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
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

// Shards of one campaign at most (a shard holds whole seeds; a campaign at most 10^7 of them).
constexpr long long kMaxShards = 10'000'000;
constexpr long long kMaxInt = std::numeric_limits<int>::max();
constexpr long long kMaxInteger = std::numeric_limits<long long>::max();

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

// `dir` and its parents made. @throws std::runtime_error naming it and why it cannot be.
void MakeDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot make directory " + dir.string() + ": " +
                             (ec ? ec.message() : std::string("a file is in the way")));
  }
}

// `dir` made empty (what an earlier, interrupted worker left there removed).
void MakeEmptyDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  if (ec) throw std::runtime_error("cannot empty " + dir.string() + ": " + ec.message());
  MakeDirectory(dir);
}

// The exit status a worker uses for a failure outside the episode (sysexits.h EX_TEMPFAIL: the
// disk full, ...): `vantage episode` exits with it, and the campaign redoes such an episode.
constexpr int kExitEnvironmental = 75;

// The result line of a worker that has ended with `status` (killed for being over time when
// `over_time`).
ResultLine WorkerResult(const Running& worker, int status, bool over_time, double timeout_s) {
  ResultLine line;
  line.seed = worker.item.seed;
  line.policy = worker.item.policy;
  line.objects = worker.item.objects;
  if (over_time) {
    line.result = "timeout";
    std::ostringstream reason;
    reason << "worker exceeded the episode timeout of " << timeout_s << " s";
    line.reason = reason.str();
    line.reason_kind = ToString({WorkerFailureKind::Kind::kTimeout, 0});
  } else if (WIFSIGNALED(status)) {
    line.result = "error";
    line.reason = std::string("worker killed by signal ") + std::to_string(WTERMSIG(status)) +
                  " (" + ::strsignal(WTERMSIG(status)) + ")";
    line.reason_kind = ToString({WorkerFailureKind::Kind::kSignal, WTERMSIG(status)});
    line.environmental = IsEnvironmentalSignal(WTERMSIG(status));
  } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    const std::string last = LastLine(worker.dir / "worker.log");
    line.result = "error";
    line.reason = "worker exited with status " + std::to_string(WEXITSTATUS(status)) + ": " + last;
    line.reason_kind = ToString({WorkerFailureKind::Kind::kExitStatus, WEXITSTATUS(status)});
    line.environmental = WEXITSTATUS(status) == kExitEnvironmental || IsEnvironmentalMessage(last);
  } else {
    try {
      line = ReadEpisodeResult(worker.dir, worker.item);
    } catch (const std::runtime_error& e) {
      line.result = "error";
      line.reason = std::string("worker finished but its result is unreadable: ") + e.what();
      line.reason_kind = ToString({WorkerFailureKind::Kind::kUnreadableResult, 0});
    }
  }
  return line;
}

// SIGINT, SIGTERM and SIGHUP, while an object lives, set a flag the runner polls instead of
// ending the process (one that was ignored when the run started stays ignored); the previous
// handlers come back with its destructor. Forked workers set theirs back to the default
// (StartChild).
class StopSignals {
 public:
  StopSignals() {
    received_ = 0;
    for (std::size_t i = 0; i < std::size(kSignals); ++i) {
      struct sigaction now {};
      ::sigaction(kSignals[i], nullptr, &previous_[i]);
      if (previous_[i].sa_handler == SIG_IGN) continue;
      now.sa_handler = [](int signal_number) { received_ = signal_number; };
      ::sigemptyset(&now.sa_mask);
      ::sigaction(kSignals[i], &now, nullptr);
    }
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < std::size(kSignals); ++i) {
      ::sigaction(kSignals[i], &previous_[i], nullptr);
    }
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  /// The last stop signal received since construction, or 0.
  static int Received() { return received_; }

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
  static inline volatile std::sig_atomic_t received_ = 0;
  struct sigaction previous_[std::size(kSignals)]{};
};

// Sends SIGTERM to every running worker's process group, waits up to 3 s for them to end, then
// SIGKILLs the groups still there. Leaves them to be reaped.
void StopWorkers(const std::vector<Running>& running, std::ostream* log) {
  if (running.empty()) return;
  if (log != nullptr) {
    *log << "stopping " << running.size() << " running worker(s); their episodes are left to "
         << "--resume\n"
         << std::flush;
  }
  for (const Running& r : running) ::kill(-r.pid, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::seconds(3);
  for (const Running& r : running) {
    for (;;) {
      siginfo_t info{};
      const int got = ::waitid(P_PID, static_cast<id_t>(r.pid), &info, WEXITED | WNOHANG | WNOWAIT);
      if (got != 0 || info.si_pid == r.pid || Clock::now() > deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  for (const Running& r : running) ::kill(-r.pid, SIGKILL);
}

// Appends `line` and '\n' to `path` in one write(2) (O_APPEND, no symlink followed).
void AppendLine(const std::filesystem::path& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot append to " + path.string() + ": " + std::strerror(errno));
  }
  const std::string text = line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int error = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) {
    throw std::runtime_error("cannot append to " + path.string() + ": " +
                             (n < 0 ? std::strerror(error) : "short write"));
  }
}

// Carries out what AuditResults found in DIR/results.jsonl, each with a note to `log`: the lines
// refused or redone go to DIR/results.rejected.jsonl ({"line", "reason", "text"}), the rest are
// rewritten in place (atomically) when any went; a torn last line is dropped. Returns the length
// of results.jsonl to keep.
std::size_t ApplyAudit(const std::filesystem::path& dir, const ResultsAudit& audit,
                       std::ostream* log) {
  const std::filesystem::path results_path = dir / "results.jsonl";
  std::vector<BadResultLine> removed = audit.refused;
  for (const BadResultLine& b : audit.redo) removed.push_back(b);
  std::sort(removed.begin(), removed.end(),
            [](const BadResultLine& a, const BadResultLine& b) { return a.line < b.line; });
  if (audit.torn_line > 0) {
    removed.push_back(
        {audit.torn_line, "a torn last line (no newline) left by a killed run", audit.torn_text});
  }
  int noted = 0;
  for (const BadResultLine& b : removed) {
    if (log != nullptr && noted < 10) {
      *log << "vantage: note: " << results_path.string() << ": line " << b.line << ": " << b.reason
           << ": moved to results.rejected.jsonl, its episode is redone\n";
    }
    ++noted;
    nlohmann::ordered_json j;
    j["line"] = b.line;
    j["reason"] = b.reason;
    j["text"] = b.text;
    AppendLine(dir / "results.rejected.jsonl",
               j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  }
  if (log != nullptr && noted > 10) {
    *log << "vantage: note: " << results_path.string() << ": " << noted - 10
         << " more lines moved to results.rejected.jsonl\n";
  }
  if (log != nullptr) *log << std::flush;
  std::string kept;
  for (const std::string& text : audit.done_texts) kept += text + "\n";
  if (audit.refused.empty() && audit.redo.empty()) {
    // Only a torn tail (or nothing) to drop: truncating keeps every byte of the whole lines.
    std::error_code ec;
    const auto size = std::filesystem::file_size(results_path, ec);
    return ec ? 0 : static_cast<std::size_t>(size) - audit.torn_text.size();
  }
  common::WriteFileAtomically(results_path, kept);
  return kept.size();
}

}  // namespace

namespace {

// The campaign locks this process holds, by .lock's (device, inode), each with the pid that took
// it (a forked child inherits the table but not the record locks). Guards against a second
// CampaignLock on one directory in one process, which a record lock would grant, and whose close
// would drop the first one's lock.
struct HeldLocks {
  std::mutex mutex;
  std::map<std::pair<unsigned long long, unsigned long long>, pid_t> held;
};
HeldLocks& Held() {
  static HeldLocks* const held = new HeldLocks;  // never destroyed: a lock may outlive statics
  return *held;
}

std::runtime_error DirectoryInUse(const std::filesystem::path& dir, const std::string& holder) {
  return std::runtime_error(dir.string() + " is in use by another vantage campaign" +
                            (holder.empty() ? std::string() : " (pid " + holder + ")") +
                            "; wait for it to finish or stop it first");
}

}  // namespace

CampaignLock::CampaignLock(const std::filesystem::path& dir, std::chrono::milliseconds wait) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0) {
    throw std::runtime_error("cannot write to campaign directory " + dir.string() +
                             (ec ? ": " + ec.message() : std::string(": not writable")));
  }
  const std::filesystem::path path = dir / ".lock";
  HeldLocks& held = Held();
  {
    // Checked before .lock is opened: opening and closing it again here would drop the lock.
    const std::lock_guard<std::mutex> guard(held.mutex);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      const auto it = held.held.find({st.st_dev, st.st_ino});
      if (it != held.held.end() && it->second == ::getpid()) {
        throw DirectoryInUse(dir, std::to_string(::getpid()));
      }
    }
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw std::runtime_error("cannot write to campaign directory " + dir.string() + ": " +
                               std::strerror(errno));
    }
    if (::fstat(fd_, &st) != 0) {
      const int error = errno;
      ::close(fd_);
      throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(error));
    }
    file_ = {st.st_dev, st.st_ino};
    held.held[file_] = ::getpid();  // reserved while the lock is waited for
  }
  auto give_up = [&](const std::runtime_error& error) {
    {
      const std::lock_guard<std::mutex> guard(held.mutex);
      held.held.erase(file_);
    }
    ::close(fd_);
    fd_ = -1;
    return error;
  };
  struct flock whole {};
  whole.l_type = F_WRLCK;
  whole.l_whence = SEEK_SET;  // l_start = l_len = 0: the whole file
  const auto deadline = Clock::now() + wait;
  while (::fcntl(fd_, F_SETLK, &whole) != 0) {
    if (errno == EINTR) continue;
    if (errno != EACCES && errno != EAGAIN) {
      throw give_up(
          std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(errno)));
    }
    if (Clock::now() >= deadline) {
      // The holder as the kernel names it; else as it wrote it (another pid namespace, NFS).
      struct flock probe = whole;
      std::string holder;
      if (::fcntl(fd_, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK && probe.l_pid > 0) {
        holder = std::to_string(probe.l_pid);
      } else {
        try {
          holder = ReadTextFile(path);
        } catch (const std::exception&) {
        }
      }
      throw give_up(DirectoryInUse(dir, holder));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The pid is only for the message of a refused second run; the lock itself holds.
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ < 0) return;
  HeldLocks& held = Held();
  const std::lock_guard<std::mutex> guard(held.mutex);
  held.held.erase(file_);
  ::close(fd_);  // drops the record lock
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
  if (n > kMaxShards) {
    throw std::runtime_error("--shard: '" + text + "' has more than " + std::to_string(kMaxShards) +
                             " shards");
  }
  return {static_cast<int>(i), static_cast<int>(n)};
}

namespace {

// The first field of a campaign.json whose value no `vantage campaign` command line gives (a file
// edited by hand or damaged), or "".
std::string CheckSpecValues(const CampaignSpec& s) {
  if (s.seeds.first < 0 || s.seeds.last < s.seeds.first) return "seeds";
  std::set<std::string> policies(s.policies.begin(), s.policies.end());
  if (s.policies.empty() || policies.size() != s.policies.size() || policies.count("") != 0) {
    return "policies";
  }
  if (s.objects.first < 1 || s.objects.last < s.objects.first) return "objects";
  if (s.visible &&
      !(0.0 <= s.visible->lo && s.visible->lo <= s.visible->hi && s.visible->hi <= 1.0)) {
    return "visible";
  }
  if (s.shard_count < 1 || s.shard_index < 0 || s.shard_index >= s.shard_count) return "shard";
  return "";
}

}  // namespace

std::string CampaignSpec::ToJson() const {
  nlohmann::ordered_json j;
  j["schema"] = "vantage.campaign/1";
  j["seeds"] = {seeds.first, seeds.last};
  j["policies"] = policies;
  if (!policy_sources.empty()) j["policy_sources"] = policy_sources;
  j["objects"] = {objects.first, objects.last};
  j["visible"] =
      visible ? nlohmann::ordered_json{visible->lo, visible->hi} : nlohmann::ordered_json(nullptr);
  if (graspable) j["graspable"] = true;
  j["shard"] = {shard_index, shard_count};
  j["episode_args"] = episode_args;
  if (!suite.empty()) {
    j["suite"] = {{"name", suite}, {"version", suite_version}, {"file", suite_file}};
  }
  if (!scenes.empty()) j["scenes"] = scenes;
  if (!db.empty()) j["db"] = db;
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
    s.seeds = {JsonInteger(j.at("seeds").at(0), 0, kMaxInteger),
               JsonInteger(j.at("seeds").at(1), 0, kMaxInteger)};
    field = "policies";
    s.policies = j.at("policies").get<std::vector<std::string>>();
    field = "policy_sources";
    if (j.contains("policy_sources")) {
      s.policy_sources = j.at("policy_sources").get<std::map<std::string, std::string>>();
    }
    field = "objects";
    s.objects = {JsonInteger(j.at("objects").at(0), 1, kMaxInteger),
                 JsonInteger(j.at("objects").at(1), 1, kMaxInteger)};
    field = "visible";
    if (!j.at("visible").is_null()) {
      s.visible =
          RealRange{j.at("visible").at(0).get<double>(), j.at("visible").at(1).get<double>()};
    }
    field = "graspable";
    s.graspable = j.contains("graspable") && j.at("graspable").get<bool>();
    field = "shard";
    s.shard_index = static_cast<int>(JsonInteger(j.at("shard").at(0), 0, kMaxShards));
    s.shard_count = static_cast<int>(JsonInteger(j.at("shard").at(1), 0, kMaxShards));
    field = "episode_args";
    s.episode_args = j.at("episode_args").get<std::vector<std::string>>();
    field = "suite";
    if (j.contains("suite")) {
      s.suite = j.at("suite").at("name").get<std::string>();
      s.suite_version = static_cast<int>(JsonInteger(j.at("suite").at("version"), 0, kMaxInt));
      s.suite_file = j.at("suite").value("file", "");
    }
    field = "scenes";
    if (j.contains("scenes")) s.scenes = j.at("scenes").get<std::vector<std::string>>();
    field = "db";
    if (j.contains("db")) s.db = j.at("db").get<std::string>();
    field = CheckSpecValues(s);
    if (!field.empty()) throw std::runtime_error("out of range");
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(source + ": not JSON (byte " + std::to_string(e.byte) +
                             "): not a campaign.json");
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's ids: 3xx wrong type, 4xx missing (out of range).
    throw std::runtime_error(source + ": field '" + field +
                             "': " + (e.id >= 400 ? "missing" : "has the wrong type"));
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
  if (suite != o.suite || suite_version != o.suite_version) {
    auto name = [](const std::string& n, int v) {
      return n.empty() ? std::string("(none)") : n + " version " + std::to_string(v);
    };
    return "--suite: " + name(suite, suite_version) + " vs " + name(o.suite, o.suite_version);
  }
  if (scenes != o.scenes) return "scene files: '" + join(scenes) + "' vs '" + join(o.scenes) + "'";
  if (seeds.first != o.seeds.first || seeds.last != o.seeds.last) {
    return "--seeds: " + range(seeds) + " vs " + range(o.seeds);
  }
  if (policies != o.policies) return "--policies: " + join(policies) + " vs " + join(o.policies);
  for (const std::string& p : policies) {
    if (PolicyArgument(p) != o.PolicyArgument(p)) {
      return "--policies: " + p + " is " + PolicyArgument(p) + " vs " + o.PolicyArgument(p);
    }
  }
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
  if (db != o.db) {
    return "--db: " + (db.empty() ? std::string("(default)") : db) + " vs " +
           (o.db.empty() ? std::string("(default)") : o.db);
  }
  if (episode_args != o.episode_args) {
    return "episode options: '" + join(episode_args) + "' vs '" + join(o.episode_args) + "'";
  }
  return "";
}

std::string CampaignSpec::PolicyArgument(const std::string& policy) const {
  const auto it = policy_sources.find(policy);
  return it != policy_sources.end() ? it->second : policy;
}

std::vector<WorkItem> PlanItems(const CampaignSpec& spec) {
  std::vector<WorkItem> items;
  for (long long seed = spec.seeds.first; seed <= spec.seeds.last; ++seed) {
    const long long mod = ((seed % spec.shard_count) + spec.shard_count) % spec.shard_count;
    if (mod != spec.shard_index) continue;
    if (!spec.scenes.empty()) {
      if (seed < 0 || seed >= static_cast<long long>(spec.scenes.size())) {
        throw std::runtime_error("--seeds: " + std::to_string(seed) + " is not a scene of the " +
                                 std::to_string(spec.scenes.size()) +
                                 " scene files (their indices are 0.." +
                                 std::to_string(spec.scenes.size() - 1) + ")");
      }
      for (const std::string& policy : spec.policies) {
        items.push_back({seed, policy, 0, spec.scenes[static_cast<std::size_t>(seed)]});
      }
      continue;
    }
    const auto span = static_cast<std::uint64_t>(spec.objects.size());
    const int objects = static_cast<int>(
        spec.objects.first +
        static_cast<long long>(common::SplitMix64(static_cast<std::uint64_t>(seed)) % span));
    for (const std::string& policy : spec.policies) items.push_back({seed, policy, objects, ""});
  }
  return items;
}

std::vector<std::string> EpisodeArgv(const CampaignSpec& spec, const RunnerOptions& options,
                                     const WorkItem& item) {
  std::vector<std::string> argv = options.episode_command;
  if (!item.scene.empty()) {
    argv.insert(argv.end(), {"--scene", item.scene, "--policy", spec.PolicyArgument(item.policy)});
  } else {
    argv.insert(argv.end(),
                {"--seed", std::to_string(item.seed), "--policy", spec.PolicyArgument(item.policy),
                 "--objects", std::to_string(item.objects)});
    if (spec.visible) {
      std::ostringstream band;
      band << spec.visible->lo << ".." << spec.visible->hi;
      argv.insert(argv.end(), {"--visible", band.str()});
    }
    if (spec.graspable) argv.push_back("--graspable");
  }
  if (!spec.db.empty()) argv.insert(argv.end(), {"--db", spec.db});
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
  std::string field = "result.outcome";
  try {
    r.result = j.at("result").at("outcome").get<std::string>();
    field = "result.reason";
    r.reason = j.at("result").value("reason", "");
    r.reason_kind = j.at("result").value("reason_kind", "");
    if (r.reason_kind.empty()) r.reason_kind = DeriveReasonKind(r.result, r.reason);
    field = "totals.observations";
    r.observations = static_cast<int>(JsonInteger(j.at("totals").at("observations"), 0, kMaxInt));
    field = "totals.cost.total";
    r.cost = j.at("totals").at("cost").at("total").get<double>();
    field = "totals.robot_time_s";
    r.robot_time_s = j.at("totals").value("robot_time_s", 0.0);
    field = "truth";
    if (j.contains("truth") && j["truth"].contains("visible_fraction")) {
      r.visible_fraction = j["truth"]["visible_fraction"].get<double>();
    }
    if (j.contains("truth") && j["truth"].contains("class")) {
      r.target_class = j["truth"]["class"].get<std::string>();
    }
    if (j.contains("truth") && j["truth"].contains("oracle_graspable")) {
      r.oracle_graspable = j["truth"]["oracle_graspable"].get<bool>() ? 1 : 0;
    }
    field = "truth_probe";
    if (j.contains("truth_probe")) r.truth_probe = TruthProbeTotals::FromJson(j["truth_probe"]);
    field = "inputs.objects";
    if (j.contains("inputs") && j["inputs"].contains("objects")) {
      r.objects = static_cast<int>(JsonInteger(j["inputs"]["objects"], 0, kMaxInt));
    }
    // Version 2 (vantage.episode/2): the two metrics and the scene generator's draws.
    const nlohmann::json& result = j.at("result");
    if (result.contains("recognized")) r.recognized = result["recognized"].get<bool>() ? 1 : 0;
    if (result.contains("success")) r.success = result["success"].get<bool>() ? 1 : 0;
    if (j.contains("scene_generation") && j["scene_generation"].is_object()) {
      const nlohmann::json& g = j["scene_generation"];
      field = "scene_generation.draws";
      if (g.contains("draws"))
        r.scene_draws = static_cast<int>(JsonInteger(g["draws"], 0, kMaxInt));
      field = "scene_generation.start_views";
      if (g.contains("start_views")) {
        r.scene_start_views = static_cast<int>(JsonInteger(g["start_views"], 0, kMaxInt));
      }
    }
    if (!item.scene.empty() && j.contains("inputs") && j["inputs"].contains("scene")) {
      r.scene = j["inputs"]["scene"].get<std::string>();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": field '" + field + "': " + e.what());
  }
  return r;
}

std::vector<RunRecord> ReadRunRecords(const std::filesystem::path& dir) {
  std::vector<RunRecord> runs;
  std::ifstream in(dir / "runs.jsonl");
  for (std::string line; std::getline(in, line);) {
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      runs.push_back({static_cast<int>(JsonInteger(j.at("ran"), 0, kMaxInt)),
                      j.at("wall_s").get<double>(),
                      static_cast<int>(JsonInteger(j.at("jobs"), 0, kMaxInt)),
                      j.value("episode_wall_s", 0.0), j.value("episode_cpu_s", 0.0)});
    } catch (const std::exception&) {
      // A torn line of a killed run: that run reported nothing.
    }
  }
  return runs;
}

void WriteSummary(const std::filesystem::path& dir,
                  const std::vector<std::filesystem::path>& timed_dirs) {
  std::vector<ResultLine> results = ReadResults(dir / "results.jsonl");
  SummaryOptions options;
  const auto redo = std::remove_if(results.begin(), results.end(), NeedsRedo);
  options.to_redo = static_cast<int>(results.end() - redo);
  results.erase(redo, results.end());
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

ResultsAudit AuditResults(const CampaignSpec& spec, const std::filesystem::path& results_path) {
  const ResultsFile file = ReadResultsFile(results_path);
  ResultsAudit audit;
  audit.refused = file.bad;
  audit.torn_line = file.torn_line;
  audit.torn_text = file.torn_text;
  std::string policies;
  for (const std::string& p : spec.policies) policies += (policies.empty() ? "" : ",") + p;
  std::set<std::string> planned;  // this shard's (seed, policy) keys
  for (const WorkItem& item : PlanItems(spec)) planned.insert(ItemKey(item.seed, item.policy));
  // Per planned (seed, policy): the indices of its lines in the file.
  std::map<std::string, std::vector<std::size_t>> copies;
  for (std::size_t i = 0; i < file.results.size(); ++i) {
    const ResultLine& r = file.results[i];
    const int number = file.line_numbers[i];
    std::string outside;
    if (r.seed < spec.seeds.first || r.seed > spec.seeds.last) {
      outside = "seed " + std::to_string(r.seed) + " is outside the campaign's seeds " +
                std::to_string(spec.seeds.first) + ".." + std::to_string(spec.seeds.last);
    } else if (std::find(spec.policies.begin(), spec.policies.end(), r.policy) ==
               spec.policies.end()) {
      outside = "policy '" + r.policy + "' is not one of the campaign's (" + policies + ")";
    } else if (planned.count(ItemKey(r.seed, r.policy)) == 0) {
      outside = "seed " + std::to_string(r.seed) + " is not in shard " +
                std::to_string(spec.shard_index) + "/" + std::to_string(spec.shard_count);
    }
    if (!outside.empty()) {
      audit.refused.push_back({number, outside, file.texts[i]});
      continue;
    }
    copies[ItemKey(r.seed, r.policy)].push_back(i);
  }
  // Lines in file order: the first copy of each (seed, policy) counts, unless the copies
  // disagree; a later identical copy is refused as a repeat.
  std::vector<std::pair<int, std::size_t>> kept;  // (line number, index)
  for (const auto& [key, indices] : copies) {
    const ResultLine& first = file.results[indices.front()];
    bool agree = true;
    for (std::size_t k = 1; k < indices.size(); ++k) {
      agree = agree && file.results[indices[k]].SameResult(first);
    }
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const std::size_t i = indices[k];
      const std::string seed_policy = "seed " + std::to_string(first.seed) + " " + first.policy;
      if (!agree) {
        std::string others;
        for (std::size_t o = 0; o < indices.size(); ++o) {
          if (o != k) {
            others += (others.empty() ? "" : ", ") + std::to_string(file.line_numbers[indices[o]]);
          }
        }
        audit.refused.push_back({file.line_numbers[i],
                                 seed_policy + " has another result on line " + others,
                                 file.texts[i]});
      } else if (k > 0) {
        audit.refused.push_back({file.line_numbers[i],
                                 "repeats line " +
                                     std::to_string(file.line_numbers[indices.front()]) + " (" +
                                     seed_policy + ")",
                                 file.texts[i]});
      } else {
        kept.emplace_back(file.line_numbers[i], i);
      }
    }
  }
  std::sort(kept.begin(), kept.end());
  for (const auto& [number, i] : kept) {
    const ResultLine& r = file.results[i];
    if (NeedsRedo(r)) {
      audit.redo.push_back({number, "an environmental failure (" + r.reason + ")", file.texts[i]});
    } else {
      audit.done.push_back(r);
      audit.done_texts.push_back(file.texts[i]);
    }
  }
  std::sort(audit.refused.begin(), audit.refused.end(),
            [](const BadResultLine& a, const BadResultLine& b) { return a.line < b.line; });
  return audit;
}

std::string DescribeRefusedLines(const std::filesystem::path& results_path,
                                 const std::vector<BadResultLine>& refused) {
  if (refused.empty()) return "";
  std::string text = results_path.string() + ": line " + std::to_string(refused[0].line) + ": " +
                     refused[0].reason;
  if (refused.size() > 1) {
    text += " (and " + std::to_string(refused.size() - 1) + " more bad line" +
            (refused.size() > 2 ? "s" : "") + ": ";
    for (std::size_t i = 1; i < refused.size() && i <= 10; ++i) {
      text += (i > 1 ? ", " : "") + std::to_string(refused[i].line);
    }
    text += refused.size() > 11 ? ", ...)" : ")";
  }
  return text;
}

CampaignReport RunCampaign(const CampaignSpec& spec, const RunnerOptions& options) {
  const auto t0 = Clock::now();
  if (options.episode_command.empty()) throw std::runtime_error("no episode command");
  if (options.jobs < 1) throw std::runtime_error("--jobs must be at least 1");
  const std::filesystem::path& out = options.out_dir;
  const CampaignLock lock(out);
  const std::filesystem::path spec_path = out / "campaign.json";
  const std::filesystem::path results_path = out / "results.jsonl";
  const bool stored = std::filesystem::exists(spec_path);
  if (stored) {
    if (!options.resume) {
      throw std::runtime_error(out.string() +
                               " already holds a campaign; pass --resume to continue it or "
                               "choose another --out");
    }
    const CampaignSpec on_disk =
        CampaignSpec::FromJson(ReadTextFile(spec_path), spec_path.string());
    const std::string diff = spec.FirstDifference(on_disk);
    if (!diff.empty()) {
      throw std::runtime_error("--resume: " + out.string() + " was made with other options; " +
                               diff + " (this run vs the stored campaign.json)");
    }
  }

  // What is done already: every line checked before anything is written.
  const ResultsAudit audit = AuditResults(spec, results_path);
  if (!audit.refused.empty() && !options.repair) {
    throw std::runtime_error(
        DescribeRefusedLines(results_path, audit.refused) +
        "; nothing was run: correct or delete those lines, or resume with --repair to move them "
        "to results.rejected.jsonl and redo their episodes");
  }
  MakeDirectory(out / "episodes");
  if (!stored) common::WriteFileAtomically(spec_path, spec.ToJson());
  std::size_t valid_bytes = ApplyAudit(out, audit, options.progress);
  ResultAppender appender(results_path, valid_bytes);

  std::set<std::string> done;
  for (const ResultLine& r : audit.done) done.insert(ItemKey(r.seed, r.policy));
  const std::vector<WorkItem> items = PlanItems(spec);
  std::vector<WorkItem> todo;
  for (const WorkItem& item : items) {
    if (done.count(ItemKey(item.seed, item.policy)) == 0) todo.push_back(item);
  }
  CampaignReport report;
  report.planned = static_cast<int>(items.size());
  report.skipped = report.planned - static_cast<int>(todo.size());
  report.redone = static_cast<int>(audit.redo.size());
  Progress progress(options.progress, options.progress_is_tty, options.progress_every_s,
                    report.planned, audit.done);

  const StopSignals stop_signals;
  if (!todo.empty() && options.before_workers && StopSignals::Received() == 0) {
    options.before_workers();
  }
  std::vector<Running> running;
  std::size_t next = 0;
  double episode_wall_s = 0.0, episode_cpu_s = 0.0;
  // Reaps the workers that have ended (all of them with `block`); records each unless `discard`.
  auto reap = [&](bool block, bool discard) {
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      struct rusage usage {};
      const pid_t got = ::wait4(it->pid, &status, block ? 0 : WNOHANG, &usage);
      const double elapsed = std::chrono::duration<double>(Clock::now() - it->start).count();
      const bool over_time = got == 0 && elapsed > options.episode_timeout_s;
      if (got == 0 && !over_time) {
        ++it;
        continue;
      }
      if (over_time) {  // kill the worker's whole process group
        ::kill(-it->pid, SIGKILL);
        ::wait4(it->pid, &status, 0, &usage);
      }
      if (!discard) {
        episode_wall_s += elapsed;
        episode_cpu_s +=
            static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
        ResultLine line = WorkerResult(*it, status, over_time, options.episode_timeout_s);
        line.wall_s = elapsed;
        if (line.environmental) ++report.to_redo;
        appender.Append(line);
        progress.Record(line);
        ++report.ran;
      }
      it = running.erase(it);
      reaped = true;
    }
    return reaped;
  };
  while (StopSignals::Received() == 0 && (next < todo.size() || !running.empty())) {
    while (next < todo.size() && static_cast<int>(running.size()) < options.jobs &&
           StopSignals::Received() == 0) {
      Running r;
      r.item = todo[next++];
      r.dir = EpisodeDir(out, r.item);
      MakeEmptyDirectory(r.dir);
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
    if (!reap(false, false)) {
      progress.Tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  report.stopped_by_signal = StopSignals::Received();
  if (report.stopped_by_signal != 0) {
    reap(false, false);  // those that finished before the signal count
    StopWorkers(running, options.progress);
    reap(true, true);  // the rest are left to --resume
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
    AppendLine(out / "runs.jsonl", run.dump());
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
  for (const ResultLine& r : results) {
    if (!NeedsRedo(r)) done.insert(ItemKey(r.seed, r.policy));
  }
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
  std::optional<CampaignSpec> first_own;
  std::map<std::string, ResultLine> merged;
  std::set<std::string> redo;  // environmental failures: not merged, redone by a resume
  for (const std::filesystem::path& dir : dirs) {
    const CampaignSpec own = ReadCampaignSpec(dir);
    CampaignSpec spec = own;
    spec.shard_index = 0;
    spec.shard_count = 1;
    if (!merged_spec) {
      merged_spec = spec;
      first_own = own;
    } else if (const std::string diff = spec.FirstDifference(*merged_spec); !diff.empty()) {
      throw std::runtime_error("campaign merge: " + dir.string() +
                               " was made with other options: " + diff);
    } else if (own.shard_count != first_own->shard_count) {
      throw std::runtime_error(
          "campaign merge: " + dir.string() + " is shard " + std::to_string(own.shard_index) + "/" +
          std::to_string(own.shard_count) + " but " + dirs.front().string() + " is shard " +
          std::to_string(first_own->shard_index) + "/" + std::to_string(first_own->shard_count) +
          ": shards of different splits do not merge");
    }
    const std::filesystem::path results_path = dir / "results.jsonl";
    const ResultsAudit audit = AuditResults(own, results_path);
    if (!audit.refused.empty()) {
      throw std::runtime_error(
          "campaign merge: " + DescribeRefusedLines(results_path, audit.refused) +
          "; nothing was merged (`vantage campaign --resume --repair` with "
          "that directory's options sets it right)");
    }
    for (const BadResultLine& b : audit.redo) {
      redo.insert(ItemKey(ResultLine::FromJson(b.text).seed, ResultLine::FromJson(b.text).policy));
    }
    for (const ResultLine& r : audit.done) {
      const std::string key = ItemKey(r.seed, r.policy);
      const auto [it, inserted] = merged.emplace(key, r);
      if (!inserted && !it->second.SameResult(r)) {
        throw std::runtime_error("campaign merge: " + key + " has different results in " +
                                 dir.string() + " and an earlier directory");
      }
    }
  }
  for (const auto& [key, r] : merged) redo.erase(key);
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
      throw std::runtime_error(
          "campaign merge: " + std::to_string(missing.size()) + " of " +
          std::to_string(PlanItems(*merged_spec).size()) + " (seed/policy) results are missing (" +
          names + (missing.size() > 5 ? ", ..." : "") + ")" +
          (redo.empty()
               ? std::string()
               : ", " + std::to_string(redo.size()) + " of them environmental failures to redo") +
          ": is a shard directory missing or unfinished?");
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
