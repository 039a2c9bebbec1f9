#include "sim/campaign/results.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vantage::sim {
namespace {

constexpr long long kIntMax = std::numeric_limits<int>::max();
constexpr long long kIntMax64 = std::numeric_limits<long long>::max();

}  // namespace

std::string ToString(const WorkerFailureKind& kind) {
  using Kind = WorkerFailureKind::Kind;
  switch (kind.kind) {
    case Kind::kTimeout:
      return "timeout";
    case Kind::kSignal:
      return "signal_" + std::to_string(kind.number);
    case Kind::kExitStatus:
      return "exit_status_" + std::to_string(kind.number);
    case Kind::kUnreadableResult:
      return "unreadable_result";
  }
  return "";
}

std::optional<WorkerFailureKind> ParseWorkerFailureKind(const std::string& reason_kind) {
  using Kind = WorkerFailureKind::Kind;
  if (reason_kind == "timeout") return WorkerFailureKind{Kind::kTimeout, 0};
  if (reason_kind == "unreadable_result") return WorkerFailureKind{Kind::kUnreadableResult, 0};
  for (const auto& [prefix, kind] : {std::pair{std::string("signal_"), Kind::kSignal},
                                     std::pair{std::string("exit_status_"), Kind::kExitStatus}}) {
    if (reason_kind.rfind(prefix, 0) != 0) continue;
    const std::string digits = reason_kind.substr(prefix.size());
    if (digits.empty() || digits.size() > 3 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        (digits.size() > 1 && digits[0] == '0')) {
      return std::nullopt;
    }
    return WorkerFailureKind{kind, std::stoi(digits)};
  }
  return std::nullopt;
}

std::string DeriveReasonKind(const std::string& result, const std::string& reason) {
  using Kind = WorkerFailureKind::Kind;
  if (result == "success") return "";
  if (result == "timeout") return ToString({Kind::kTimeout, 0});
  auto starts = [&reason](const char* prefix) { return reason.rfind(prefix, 0) == 0; };
  int number = 0;
  if (std::sscanf(reason.c_str(), "worker killed by signal %d", &number) == 1) {
    return ToString({Kind::kSignal, number});
  }
  if (std::sscanf(reason.c_str(), "worker exited with status %d", &number) == 1) {
    return ToString({Kind::kExitStatus, number});
  }
  if (starts("worker finished but its result is unreadable")) {
    return ToString({Kind::kUnreadableResult, 0});
  }
  // A give-up reason: "no_feasible_grasp: f >= Q but ...".
  const std::size_t colon = reason.find(':');
  if (colon != std::string::npos && colon > 0 &&
      std::all_of(reason.begin(), reason.begin() + static_cast<std::ptrdiff_t>(colon),
                  [](char c) { return (c >= 'a' && c <= 'z') || c == '_'; })) {
    return reason.substr(0, colon);
  }
  if (result == "wrong_class" && starts("chose ")) return "wrong_class";
  double cm = 0.0, deg = 0.0;
  if (result == "wrong_pose" &&
      std::sscanf(reason.c_str(), "pose off by %lf cm and %lf", &cm, &deg) == 2) {
    const bool off_m = cm > 2.0, off_rad = deg > 15.0;
    return off_m && off_rad ? "position_and_rotation" : (off_m ? "position" : "rotation");
  }
  if (starts("the open gripper cuts")) return "gripper_collision";
  if (starts("closing the gripper does not touch")) return "no_finger_contact";
  if (starts("the sim refused the move")) return "move_refused";
  static const std::regex kNumber(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
  return std::regex_replace(reason, kNumber, "#");
}

long long JsonInteger(const nlohmann::json& value, long long lo, long long hi) {
  bool in_range = false;
  long long number = 0;
  if (value.is_number_unsigned()) {
    const auto u = value.get<unsigned long long>();
    in_range =
        hi >= 0 && u <= static_cast<unsigned long long>(hi) && static_cast<long long>(u) >= lo;
    number = static_cast<long long>(u);
  } else if (value.is_number_integer()) {
    number = value.get<long long>();
    in_range = lo <= number && number <= hi;
  }
  if (!in_range) {
    std::string text = value.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    throw std::runtime_error(text + " is not an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]");
  }
  return number;
}

std::string ResultLine::ToJsonLine() const {
  nlohmann::ordered_json j;
  j["schema"] = kResultSchema;
  j["seed"] = seed;
  j["policy"] = policy;
  j["result"] = result;
  j["reason"] = reason;
  j["reason_kind"] = reason_kind;
  j["observations"] = observations;
  j["cost"] = cost;
  j["robot_time_s"] = robot_time_s;
  j["objects"] = objects;
  j["visible_fraction"] = visible_fraction;
  j["target_class"] = target_class;
  if (oracle_graspable >= 0) j["oracle_graspable"] = oracle_graspable == 1;
  j["recognized"] =
      recognized < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(recognized == 1);
  j["success"] =
      success < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(success == 1);
  if (scene_draws >= 0) j["scene_draws"] = scene_draws;
  if (scene_start_views >= 0) j["scene_start_views"] = scene_start_views;
  if (!scene.empty()) j["scene"] = scene;
  if (truth_probe) j["truth_probe"] = truth_probe->ToJson();
  j["wall_s"] = wall_s;
  if (environmental) j["environmental"] = true;
  return j.dump();
}

ResultLine ResultLine::FromJson(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::parse_error& e) {
    const bool binary = std::any_of(line.begin(), line.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return (u < 0x20 && u != '\t') || u == 0x7f;
    });
    throw std::runtime_error(std::string(binary ? "binary data, not JSON" : "not JSON") +
                             " (byte " + std::to_string(e.byte) + ")");
  } catch (const nlohmann::json::exception&) {
    // The parser's other refusals, e.g. a number beyond a double (1e318).
    throw std::runtime_error("not JSON: a number out of range");
  }
  if (!j.is_object() || !j.contains("seed") || !j.contains("policy") || !j.contains("result")) {
    throw std::runtime_error("not a result line (no seed, policy or result)");
  }
  if (j.contains("schema")) {
    const std::string schema = j.at("schema").is_string() ? j.at("schema").get<std::string>() : "";
    if (schema != kResultSchema && schema != "vantage.result/2") {
      throw std::runtime_error("result line has schema '" + schema + "' (this version reads " +
                               kResultSchema + ", vantage.result/2 and lines without a schema)");
    }
  }
  ResultLine r;
  std::string field = "seed";
  // A count: absent is `absent`, else an integer in [0, INT_MAX].
  auto optional_int = [&j](const char* key, int absent) {
    return j.contains(key) ? static_cast<int>(JsonInteger(j.at(key), 0, kIntMax)) : absent;
  };
  try {
    r.seed = JsonInteger(j.at("seed"), 0, kIntMax64);
    field = "policy";
    r.policy = j.at("policy").get<std::string>();
    if (r.policy.empty()) throw std::runtime_error("empty");
    field = "result";
    r.result = j.at("result").get<std::string>();
    if (std::find(std::begin(kOutcomes), std::end(kOutcomes), r.result) == std::end(kOutcomes)) {
      throw std::runtime_error("'" + r.result + "' is not an outcome");
    }
    field = "reason";
    r.reason = j.value("reason", "");
    field = "reason_kind";
    r.reason_kind = j.contains("reason_kind") ? j.at("reason_kind").get<std::string>()
                                              : DeriveReasonKind(r.result, r.reason);
    field = "observations";
    r.observations = optional_int("observations", 0);
    field = "cost";
    r.cost = j.value("cost", 0.0);
    field = "robot_time_s";
    r.robot_time_s = j.value("robot_time_s", 0.0);
    field = "objects";
    r.objects = optional_int("objects", 0);
    field = "visible_fraction";
    r.visible_fraction = j.value("visible_fraction", -1.0);
    field = "target_class";
    r.target_class = j.value("target_class", "");
    field = "oracle_graspable";
    if (j.contains("oracle_graspable") && !j.at("oracle_graspable").is_null()) {
      r.oracle_graspable = j.at("oracle_graspable").get<bool>() ? 1 : 0;
    }
    field = "recognized";
    auto tri_state = [&j](const char* key) {
      return j.contains(key) && !j.at(key).is_null() ? (j.at(key).get<bool>() ? 1 : 0) : -1;
    };
    r.recognized = tri_state("recognized");
    field = "success";
    r.success = tri_state("success");
    field = "scene_draws";
    r.scene_draws = optional_int("scene_draws", -1);
    field = "scene_start_views";
    r.scene_start_views = optional_int("scene_start_views", -1);
    field = "scene";
    r.scene = j.value("scene", "");
    field = "truth_probe";
    if (j.contains("truth_probe")) r.truth_probe = TruthProbeTotals::FromJson(j.at("truth_probe"));
    field = "wall_s";
    r.wall_s = j.value("wall_s", 0.0);
    field = "environmental";
    r.environmental = j.value("environmental", false);
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error("field '" + field + "' has the wrong type");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("field '" + field + "': " + e.what());
  }
  if (!std::isfinite(r.cost) || !std::isfinite(r.robot_time_s) || !std::isfinite(r.wall_s)) {
    throw std::runtime_error("a number is not finite");
  }
  return r;
}

bool IsEnvironmentalMessage(const std::string& message) {
  for (const int code : {ENOSPC, EDQUOT, EROFS, EIO}) {
    if (message.find(std::strerror(code)) != std::string::npos) return true;
  }
  return false;
}

bool IsEnvironmentalSignal(int signal_number) {
  for (const int s : {SIGHUP, SIGINT, SIGQUIT, SIGKILL, SIGTERM, SIGXCPU, SIGXFSZ}) {
    if (signal_number == s) return true;
  }
  return false;
}

bool NeedsRedo(const ResultLine& line) {
  if (line.environmental) return true;
  if (line.result != "error") return false;
  if (const std::optional<WorkerFailureKind> kind = ParseWorkerFailureKind(line.reason_kind);
      kind && kind->kind == WorkerFailureKind::Kind::kSignal &&
      IsEnvironmentalSignal(kind->number)) {
    return true;
  }
  return IsEnvironmentalMessage(line.reason);
}

bool ResultLine::SameResult(const ResultLine& o) const {
  return seed == o.seed && policy == o.policy && result == o.result && reason == o.reason &&
         reason_kind == o.reason_kind && observations == o.observations && cost == o.cost &&
         robot_time_s == o.robot_time_s && objects == o.objects &&
         visible_fraction == o.visible_fraction && target_class == o.target_class &&
         oracle_graspable == o.oracle_graspable && environmental == o.environmental &&
         recognized == o.recognized && success == o.success && scene_draws == o.scene_draws &&
         scene_start_views == o.scene_start_views && scene == o.scene &&
         truth_probe == o.truth_probe;
}

ResultsFile ReadResultsFile(const std::filesystem::path& path) {
  ResultsFile file;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return file;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path.string() + ": not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    ++number;
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {  // a fragment a killed writer left
      file.torn_line = number;
      file.torn_text = text.substr(start);
      break;
    }
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    try {
      file.results.push_back(ResultLine::FromJson(line));
      file.line_numbers.push_back(number);
      file.texts.push_back(line);
    } catch (const std::runtime_error& e) {
      file.bad.push_back({number, e.what(), line});
    }
  }
  file.valid_bytes = file.torn_line > 0 ? start : text.size();
  return file;
}

std::vector<ResultLine> ReadResults(const std::filesystem::path& path, int* bad_lines,
                                    std::size_t* valid_bytes) {
  ResultsFile file;
  try {
    file = ReadResultsFile(path);
  } catch (const std::runtime_error&) {
    file = {};
  }
  if (bad_lines != nullptr) *bad_lines = static_cast<int>(file.bad.size());
  if (valid_bytes != nullptr) *valid_bytes = file.valid_bytes;
  return file.results;
}

ResultAppender::ResultAppender(const std::filesystem::path& path,
                               std::optional<std::size_t> valid_bytes)
    : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot open " + path.string() + ": " + std::strerror(errno));
  }
  if (valid_bytes && ::ftruncate(fd_, static_cast<off_t>(*valid_bytes)) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot truncate " + path.string() + ": " + reason);
  }
}

ResultAppender::~ResultAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultAppender::Append(const ResultLine& line) {
  const std::string text = line.ToJsonLine() + "\n";
  const ssize_t n = ::write(fd_, text.data(), text.size());
  if (n != static_cast<ssize_t>(text.size())) {
    throw std::runtime_error("cannot append to " + path_.string() + ": " +
                             (n < 0 ? std::strerror(errno) : "short write"));
  }
  if (::fsync(fd_) != 0) {
    throw std::runtime_error("cannot fsync " + path_.string() + ": " + std::strerror(errno));
  }
}

}  // namespace vantage::sim
