// Registration of every class and stable pose, candidates by e_T, and the hypotheses with their
// symmetric poses (paper V-A to V-C). See perception.h for the contract.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/parallel.h"
#include "planner/perception/perception.h"

namespace vantage::planner {
namespace {

std::uint64_t Mix(std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

const SymmetryDef* FindSymmetry(const ObjectClass& c, int label) {
  for (const SymmetryDef& s : c.symmetries) {
    if (s.label == label) return &s;
  }
  return nullptr;
}

}  // namespace

PreparedDatabase PrepareDatabase(const std::vector<ObjectClass>& classes,
                                 const PerceptionParams& params) {
  PreparedDatabase prepared;
  prepared.models.resize(classes.size());
  common::ParallelFor(static_cast<int>(classes.size()), params.threads,
                      [&](int c) { prepared.models[c] = PrepareModel(classes[c], c, params); });
  return prepared;
}

PreparedDatabase PrepareDatabase(const ObjectDatabase& database, const PerceptionParams& params) {
  return PrepareDatabase(database.classes(), params);
}

HypothesisSet GenerateHypotheses(const Observation& observation,
                                 const std::vector<ObjectClass>& classes,
                                 const PreparedDatabase& prepared, const PerceptionParams& params) {
  // The message the recognizer's give-up has always carried (episode.json keeps its bytes).
  static constexpr const char* kNoCandidateMessage =
      "no class registered below the fitness threshold";
  HypothesisSet out;
  out.class_fitness_m.assign(classes.size(), params.fitness_cap_m);
  if (prepared.models.size() != classes.size()) {
    throw std::invalid_argument("GenerateHypotheses: the prepared database has " +
                                std::to_string(prepared.models.size()) + " classes, not " +
                                std::to_string(classes.size()));
  }
  const RegistrationTarget target = PrepareTarget(observation, params);
  if (static_cast<int>(target.p_T.size()) < params.min_target_points) {
    out.status = PerceptionStatus::kTargetTooSmall;
    out.message = "the target has " + std::to_string(target.p_T.size()) +
                  " points after the registration voxel filter (min_target_points = " +
                  std::to_string(params.min_target_points) + ")";
    return out;
  }

  // Every (class, stable pose), class-major.
  std::vector<std::pair<int, int>> tasks;
  for (int c = 0; c < static_cast<int>(classes.size()); ++c) {
    for (int s = 0; s < static_cast<int>(prepared.models[c].poses.size()); ++s) {
      tasks.emplace_back(c, s);
    }
  }
  out.registrations.resize(tasks.size());
  const std::uint64_t view_seed = Mix(params.seed, target.p_T.size());
  common::ParallelFor(static_cast<int>(tasks.size()), params.threads, [&](int k) {
    const auto [c, s] = tasks[k];
    out.registrations[k] =
        RegisterPlanar(target, prepared.models[c], s, params, Mix(Mix(view_seed, c), s));
  });

  for (const PlanarRegistration& r : out.registrations) {
    if (r.ok) {
      out.class_fitness_m[r.class_index] =
          std::min(out.class_fitness_m[r.class_index], r.fitness_m);
    }
  }
  for (int c = 0; c < static_cast<int>(classes.size()); ++c) {
    if (out.class_fitness_m[c] < params.fitness_threshold_m) out.candidate_classes.push_back(c);
  }

  for (const PlanarRegistration& r : out.registrations) {
    if (!r.ok || r.fitness_m >= params.fitness_threshold_m) continue;
    const ObjectClass& cls = classes[r.class_index];
    // Symmetric poses: all corresponded template points carry one symmetric label.
    int j = 1;
    const SymmetryDef* sym = nullptr;
    if (r.corresponded_labels.size() == 1) {
      sym = FindSymmetry(cls, r.corresponded_labels[0]);
      if (sym != nullptr && sym->type == SymmetryType::kRevolution) {
        j = std::max(1, params.symmetric_poses);
      } else if (sym != nullptr && sym->type == SymmetryType::kNFold && sym->order > 1) {
        j = sym->order;
      }
    }
    for (int k = 0; k < j; ++k) {
      Hypothesis h;
      h.class_name = cls.name;
      h.class_index = r.class_index;
      h.stable_pose_index = r.stable_pose_index;
      h.symmetric_pose_index = k;
      h.fitness_m = r.fitness_m;
      h.X_WO = r.X_WO;
      if (k > 0) {
        // Rotate about the symmetry axis through point_O, in O.
        Eigen::Isometry3d R_axis = Eigen::Isometry3d::Identity();
        R_axis.linear() =
            Eigen::AngleAxisd(2.0 * std::numbers::pi * k / j, sym->axis_O.normalized())
                .toRotationMatrix();
        Eigen::Isometry3d about = Eigen::Isometry3d::Identity();
        about.translation() = sym->point_O;
        h.X_WO = r.X_WO * about * R_axis * about.inverse();
      }
      h.cloud_W.reserve(cls.cloud.p_O.size());
      h.normals_W.reserve(cls.cloud.n_O.size());
      for (const auto& p : cls.cloud.p_O) h.cloud_W.push_back(h.X_WO * p);
      for (const auto& n : cls.cloud.n_O) h.normals_W.push_back(h.X_WO.linear() * n);
      for (const Grasp& g : cls.grasps) h.X_WG.push_back(h.X_WO * g.X_OG);
      if (j > 1 && sym != nullptr && sym->type == SymmetryType::kRevolution) {
        h.sector_rad = 2.0 * std::numbers::pi / j;
        h.sector_axis_W = (h.X_WO.linear() * sym->axis_O).normalized();
        h.sector_point_W = h.X_WO * sym->point_O;
      }
      out.hypotheses.push_back(std::move(h));
    }
  }
  const double p = out.hypotheses.empty() ? 0.0 : 1.0 / static_cast<double>(out.hypotheses.size());
  for (Hypothesis& h : out.hypotheses) h.p = p;
  if (out.hypotheses.empty()) {
    out.status = PerceptionStatus::kNoCandidateClass;
    out.message = kNoCandidateMessage;
  }
  return out;
}

HypothesisSet GenerateHypotheses(const Observation& observation, const ObjectDatabase& database,
                                 const PreparedDatabase& prepared, const PerceptionParams& params) {
  return GenerateHypotheses(observation, database.classes(), prepared, params);
}

HypothesisSet GenerateHypotheses(const Observation& observation, const ObjectDatabase& database,
                                 const PerceptionParams& params) {
  return GenerateHypotheses(observation, database.classes(), PrepareDatabase(database, params),
                            params);
}

}  // namespace vantage::planner
