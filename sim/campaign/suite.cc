#include "sim/campaign/suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "planner/decision/policy.h"
#include "sim/world/scene.h"
#include "sim/world/scene_generator.h"

namespace vantage::sim {
namespace {

// "FILE:LINE: field: what".
[[noreturn]] void Fail(const std::filesystem::path& file, const YAML::Node& at,
                       const std::string& field, const std::string& what) {
  std::string line;
  if (at.IsDefined() && at.Mark().line >= 0) line = ":" + std::to_string(at.Mark().line + 1);
  throw std::runtime_error(file.string() + line + ": " + field + ": " + what);
}

// A parser's message without its leading "what: " (the caller names the field itself).
std::string Unprefixed(const std::string& message, const std::string& what) {
  const std::string prefix = what + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

std::string Scalar(const std::filesystem::path& file, const YAML::Node& node,
                   const std::string& field) {
  if (!node.IsScalar()) Fail(file, node, field, "must be a scalar");
  return node.as<std::string>();
}

}  // namespace

std::filesystem::path DefaultSuiteDir() {
  if (const char* env = std::getenv("VANTAGE_SUITES"); env != nullptr && *env != '\0') return env;
  return std::filesystem::path(VANTAGE_SIM_SOURCE_DIR) / "assets" / "suites";
}

std::vector<std::string> SuiteNames(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

Suite LoadSuite(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw std::runtime_error("suite file not found: " + file.string());
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) Fail(file, root, "(document)", "must be a mapping");
  static const std::set<std::string> kKeys = {"suite",     "version", "description",
                                              "seeds",     "objects", "visible",
                                              "graspable", "scenes",  "policies"};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (kKeys.count(key) == 0) {
      Fail(file, entry.first, key,
           "unknown key (known: suite, version, description, seeds, objects, visible, "
           "graspable, scenes, policies)");
    }
  }
  auto required = [&](const std::string& key) {
    const YAML::Node node = root[key];
    if (!node.IsDefined() || node.IsNull()) Fail(file, root, key, "missing");
    return node;
  };
  Suite suite;
  suite.file = std::filesystem::absolute(file).lexically_normal();
  suite.name = Scalar(file, required("suite"), "suite");
  if (suite.name != file.stem().string()) {
    Fail(file, root["suite"], "suite",
         "'" + suite.name + "' must equal the file's stem '" + file.stem().string() + "'");
  }
  {
    const YAML::Node node = required("version");
    int version = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, version) || version < 1) {
      Fail(file, node, "version", "must be an integer ≥ 1");
    }
    suite.version = version;
  }
  if (root["description"].IsDefined() && !root["description"].IsNull()) {
    suite.description = Scalar(file, root["description"], "description");
  }
  const YAML::Node policies = required("policies");
  if (!policies.IsSequence() || policies.size() == 0) {
    Fail(file, policies, "policies", "must be a non-empty list");
  }
  const std::vector<std::string> known = planner::PolicyNames();
  for (const YAML::Node& p : policies) {
    const std::string name = Scalar(file, p, "policies");
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      Fail(file, p, "policies", "unknown policy '" + name + "'");
    }
    if (std::find(suite.policies.begin(), suite.policies.end(), name) != suite.policies.end()) {
      Fail(file, p, "policies", "'" + name + "' is listed twice");
    }
    suite.policies.push_back(name);
  }
  const bool has_scenes = root["scenes"].IsDefined() && !root["scenes"].IsNull();
  if (has_scenes) {
    for (const char* key : {"seeds", "objects", "visible", "graspable"}) {
      if (root[key].IsDefined()) {
        Fail(file, root[key], key,
             "a suite of scene files takes no seeds, objects, visible or "
             "graspable (the scene files fix them)");
      }
    }
    const YAML::Node scenes = root["scenes"];
    if (!scenes.IsSequence() || scenes.size() == 0) {
      Fail(file, scenes, "scenes", "must be a non-empty list of scene files");
    }
    for (const YAML::Node& s : scenes) {
      const std::filesystem::path path =
          (suite.file.parent_path() / Scalar(file, s, "scenes")).lexically_normal();
      try {
        LoadScene(path);
      } catch (const std::runtime_error& e) {
        Fail(file, s, "scenes", e.what());
      }
      suite.scenes.push_back(path);
    }
    suite.seeds = {0, static_cast<long long>(suite.scenes.size()) - 1};
    return suite;
  }
  try {
    suite.seeds = ParseIntRange(Scalar(file, required("seeds"), "seeds"), "seeds");
    if (suite.seeds.first < 0) throw std::runtime_error("seeds: seeds must be ≥ 0");
  } catch (const std::runtime_error& e) {
    Fail(file, root["seeds"], "seeds", Unprefixed(e.what(), "seeds"));
  }
  try {
    suite.objects = ParseIntRange(Scalar(file, required("objects"), "objects"), "objects");
    if (suite.objects.first < 1) throw std::runtime_error("objects: at least 1 object");
  } catch (const std::runtime_error& e) {
    Fail(file, root["objects"], "objects", Unprefixed(e.what(), "objects"));
  }
  if (root["visible"].IsDefined() && !root["visible"].IsNull()) {
    try {
      suite.visible = ParseRealRange(Scalar(file, root["visible"], "visible"), "visible");
    } catch (const std::runtime_error& e) {
      Fail(file, root["visible"], "visible", Unprefixed(e.what(), "visible"));
    }
    const std::string why = CheckVisibleBand({suite.visible->lo, suite.visible->hi},
                                             static_cast<int>(suite.objects.first));
    if (!why.empty()) Fail(file, root["visible"], "visible", why);
  }
  if (root["graspable"].IsDefined() && !root["graspable"].IsNull()) {
    bool graspable = false;
    if (!root["graspable"].IsScalar() ||
        !YAML::convert<bool>::decode(root["graspable"], graspable)) {
      Fail(file, root["graspable"], "graspable", "must be true or false");
    }
    suite.graspable = graspable;
  }
  return suite;
}

Suite FindSuite(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
  if (is_path) return LoadSuite(name_or_path);
  const std::filesystem::path dir = DefaultSuiteDir();
  const std::filesystem::path file = dir / (name_or_path + ".yaml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    std::string names;
    for (const std::string& n : SuiteNames(dir)) names += (names.empty() ? "" : ", ") + n;
    throw std::runtime_error("--suite: no suite named '" + name_or_path + "' in " + dir.string() +
                             " (known: " + (names.empty() ? "none" : names) + ")");
  }
  return LoadSuite(file);
}

CampaignSpec SuiteCampaign(const Suite& suite) {
  CampaignSpec spec;
  spec.suite = suite.name;
  spec.suite_version = suite.version;
  spec.suite_file = suite.file.string();
  spec.seeds = suite.seeds;
  spec.policies = suite.policies;
  if (suite.scenes.empty()) {
    spec.objects = suite.objects;
    spec.visible = suite.visible;
    spec.graspable = suite.graspable;
  } else {
    for (const std::filesystem::path& p : suite.scenes) spec.scenes.push_back(p.string());
  }
  return spec;
}

}  // namespace vantage::sim
