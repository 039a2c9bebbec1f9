#include "sim/campaign/results.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace vantage::sim {

std::string DeriveReasonKind(const std::string& result, const std::string& reason) {
  if (result == "success") return "";
  if (result == "timeout") return "timeout";
  auto starts = [&reason](const char* prefix) { return reason.rfind(prefix, 0) == 0; };
  int number = 0;
  if (std::sscanf(reason.c_str(), "worker killed by signal %d", &number) == 1) {
    return "signal_" + std::to_string(number);
  }
  if (std::sscanf(reason.c_str(), "worker exited with status %d", &number) == 1) {
    return "exit_status_" + std::to_string(number);
  }
  if (starts("worker finished but its result is unreadable")) return "unreadable_result";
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

std::string ResultLine::ToJsonLine() const {
  nlohmann::ordered_json j;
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
  if (truth_probe) j["truth_probe"] = truth_probe->ToJson();
  j["wall_s"] = wall_s;
  return j.dump();
}

ResultLine ResultLine::FromJson(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("seed") || !j.contains("policy") || !j.contains("result")) {
    throw std::runtime_error("result line lacks seed, policy or result");
  }
  ResultLine r;
  try {
    r.seed = j.at("seed").get<long long>();
    r.policy = j.at("policy").get<std::string>();
    r.result = j.at("result").get<std::string>();
    r.reason = j.value("reason", "");
    r.reason_kind = j.contains("reason_kind") ? j.at("reason_kind").get<std::string>()
                                              : DeriveReasonKind(r.result, r.reason);
    r.observations = j.value("observations", 0);
    r.cost = j.value("cost", 0.0);
    r.robot_time_s = j.value("robot_time_s", 0.0);
    r.objects = j.value("objects", 0);
    r.visible_fraction = j.value("visible_fraction", -1.0);
    r.target_class = j.value("target_class", "");
    if (j.contains("oracle_graspable") && !j.at("oracle_graspable").is_null()) {
      r.oracle_graspable = j.at("oracle_graspable").get<bool>() ? 1 : 0;
    }
    if (j.contains("truth_probe")) r.truth_probe = TruthProbeTotals::FromJson(j.at("truth_probe"));
    r.wall_s = j.value("wall_s", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("result line has a field of the wrong type: ") + e.what());
  }
  return r;
}

bool ResultLine::SameResult(const ResultLine& o) const {
  return seed == o.seed && policy == o.policy && result == o.result && reason == o.reason &&
         reason_kind == o.reason_kind && observations == o.observations && cost == o.cost &&
         robot_time_s == o.robot_time_s && objects == o.objects &&
         visible_fraction == o.visible_fraction && target_class == o.target_class &&
         oracle_graspable == o.oracle_graspable && truth_probe == o.truth_probe;
}

std::vector<ResultLine> ReadResults(const std::filesystem::path& path, int* bad_lines,
                                    std::size_t* valid_bytes) {
  if (bad_lines != nullptr) *bad_lines = 0;
  if (valid_bytes != nullptr) *valid_bytes = 0;
  std::vector<ResultLine> results;
  std::ifstream in(path, std::ios::binary);
  if (!in) return results;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a fragment a killed writer left: ignore
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    try {
      results.push_back(ResultLine::FromJson(line));
    } catch (const std::runtime_error&) {
      if (bad_lines != nullptr) ++*bad_lines;
    }
  }
  if (valid_bytes != nullptr) *valid_bytes = start;
  return results;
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
