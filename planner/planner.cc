#include "planner/planner.h"

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <stdexcept>

#include "planner/core/input_file.h"
#include "planner/decision/params_yaml.h"
#include "planner/decision/perception_functions.h"

namespace vantage::planner {
namespace {

constexpr Ablation kAllAblations[] = {Ablation::kOracleSegmentation, Ablation::kNoPriors,
                                      Ablation::kNoSymmetry};

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

PlannerParams LoadPlannerParams(const std::optional<std::filesystem::path>& file) {
  PlannerParams params;
  if (!file) return params;
  // A FIFO, a device, a directory or a file over 16 MiB is refused before it is read.
  const std::string text = ReadInputFile(*file, kMaxTextInputBytes, "params file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file->string() + ": " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(file->string() + ": expected a map at the top");
  for (const auto& entry : root) {
    if (!entry.first.IsScalar()) {
      throw std::runtime_error(file->string() + ": a key must be a word");
    }
    const std::string key = entry.first.Scalar();
    if (key == "perception") {
      YAML::Emitter out;
      out << entry.second;
      params.perception = PerceptionParamsFromYaml(out.c_str(), file->string() + ": perception");
    } else if (key == "decision") {
      ApplyDecisionYaml(entry.second, file->string() + ": decision", params.decision);
    } else {
      throw std::runtime_error(file->string() + ": unknown key '" + key +
                               "' (known: perception, decision)");
    }
  }
  return params;
}

std::string_view ToString(Ablation ablation) {
  switch (ablation) {
    case Ablation::kOracleSegmentation:
      return "oracle-segmentation";
    case Ablation::kNoPriors:
      return "no-priors";
    case Ablation::kNoSymmetry:
      return "no-symmetry";
  }
  return "unknown";
}

std::vector<std::string> AblationNames() {
  std::vector<std::string> names;
  for (const Ablation a : kAllAblations) names.emplace_back(ToString(a));
  return names;
}

Ablation ParseAblation(std::string_view name) {
  for (const Ablation a : kAllAblations) {
    if (ToString(a) == name) return a;
  }
  throw std::runtime_error("unknown ablation '" + std::string(name) +
                           "' (known: " + Joined(AblationNames()) + ")");
}

bool RunSettings::Has(Ablation a) const {
  return std::find(ablations.begin(), ablations.end(), a) != ablations.end();
}

PlannerParams ApplyRunSettings(PlannerParams params, const RunSettings& settings) {
  params.perception.threads = settings.threads;
  if (settings.Has(Ablation::kNoSymmetry)) params.perception.symmetric_poses = 1;
  DecisionParams& dp = params.decision;
  dp.num_threads = settings.threads;
  dp.seed = settings.seed;
  if (settings.max_observations > 0) dp.max_observations = settings.max_observations;
  if (settings.Has(Ablation::kNoPriors)) dp.belief.use_priors = false;
  return params;
}

std::unique_ptr<Policy> MakeNamedPolicy(std::string_view name) {
  std::unique_ptr<Policy> policy = MakePolicy(name);
  if (!policy) {
    throw std::runtime_error("unknown policy '" + std::string(name) +
                             "' (known: " + Joined(PolicyNames()) + ")");
  }
  return policy;
}

std::unique_ptr<Recognizer> MakeRecognizer(const ObjectDatabase& database,
                                           PreparationCache& preparations,
                                           const PlannerParams& params,
                                           std::unique_ptr<Policy> policy,
                                           const RecognizerSetup& setup) {
  DecisionParams decision = params.decision;
  decision.rig = setup.rig;
  return std::make_unique<Recognizer>(
      database.classes(), setup.hint_W, std::move(decision), std::move(policy),
      MakePerceptionFunctions(database, preparations, params.perception, setup.oracle_labels));
}

}  // namespace vantage::planner
