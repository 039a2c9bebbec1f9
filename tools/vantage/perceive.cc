// `vantage perceive`: segmentation, obstacle primitives, registration and hypotheses on any PCD
// cloud (a real sensor's, in its optical frame, or one from `vantage scan`), written as JSON.

#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "planner/objects/object_database.h"
#include "planner/perception/pcd_io.h"
#include "planner/perception/perception.h"
#include "tools/vantage/command.h"
#include "tools/vantage/perceive_picture.h"

namespace vantage::tools {
namespace {

using nlohmann::json;

Eigen::Vector3d ParseVector(const std::string& text, const std::string& option) {
  std::stringstream in(text);
  Eigen::Vector3d v;
  char c1 = 0, c2 = 0;
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !v.allFinite()) {
    throw std::runtime_error("option " + option + ": expected x,y,z, got '" + text + "'");
  }
  std::string rest;
  if (in >> rest)
    throw std::runtime_error("option " + option + ": trailing text in '" + text + "'");
  return v;
}

json Matrix(const Eigen::Isometry3d& X) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back({X.matrix()(r, 0), X.matrix()(r, 1), X.matrix()(r, 2), X.matrix()(r, 3)});
  }
  return rows;
}

json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : p) c += q;
  return p.empty() ? c : Eigen::Vector3d(c / static_cast<double>(p.size()));
}

json Primitive(const planner::ObstaclePrimitive& p) {
  using Kind = planner::ObstaclePrimitive::Kind;
  if (p.kind == Kind::kBox) {
    return {{"kind", "box"}, {"X_WB", Matrix(p.X_WB)}, {"half_extents_m", Vec(p.half_extents_m)}};
  }
  json j = {{"kind", p.kind == Kind::kSphere ? "sphere" : "cylinder"},
            {"center_W", Vec(p.center_W)},
            {"radius_m", p.radius_m},
            {"z_min_m", p.z_min_m},
            {"z_max_m", p.z_max_m}};
  if (p.kind == Kind::kCylinder) j["axis_W"] = Vec(p.axis_W);
  return j;
}

struct Options {
  std::string cloud, hint, sensor_origin = "0,0,0", frame_up = "auto", params, out, db, png;
};

int Run(const Options& o) {
  const planner::PerceptionParams params =
      o.params.empty() ? planner::PerceptionParams{} : planner::LoadPerceptionParams(o.params);
  const Eigen::Vector3d hint_C = ParseVector(o.hint, "--hint");
  const Eigen::Vector3d origin_C = ParseVector(o.sensor_origin, "--sensor-origin");
  std::optional<Eigen::Vector3d> up_C;
  if (o.frame_up != "auto") {
    up_C = ParseVector(o.frame_up, "--frame-up");
    if (up_C->norm() == 0.0) throw std::runtime_error("option --frame-up: zero vector");
  }
  const std::vector<Eigen::Vector3d> p_C = planner::LoadPcdPoints(o.cloud);
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(
      o.db.empty() ? planner::DefaultObjectDatabaseDir() : std::filesystem::path(o.db));

  json out = {{"schema", "vantage.perceive/1"}, {"cloud", o.cloud}, {"points", p_C.size()}};
  const auto finish = [&](planner::PerceptionStatus status, const std::string& message) {
    out["status"] = std::string(planner::ToString(status));
    if (!message.empty()) out["message"] = message;
    common::WriteFileAtomically(o.out, out.dump(2) + "\n");
    if (status != planner::PerceptionStatus::kOk) {
      std::cerr << "vantage: error: " << o.cloud << ": " << planner::ToString(status) << ": "
                << message << " (status written to " << o.out << ")\n";
      return kExitError;
    }
    return kExitOk;
  };

  // "Up" from the dominant plane (or the plane normal to --frame-up): W has z up, origin on the
  // table below the sensor. Everything below is in W; X_CW maps it back to the cloud's frame.
  const planner::UpFrame up = planner::EstimateUpFrame(p_C, origin_C, up_C, params);
  if (up.status != planner::PerceptionStatus::kOk) return finish(up.status, up.message);
  const Eigen::Isometry3d X_CW = up.X_WC.inverse();
  out["X_CW"] = Matrix(X_CW);
  planner::Scan scan;
  scan.p_W.reserve(p_C.size());
  for (const auto& p : p_C) scan.p_W.push_back(up.X_WC * p);
  scan.origin_W.assign(scan.p_W.size(), up.X_WC * origin_C);

  const planner::Segmentation seg = planner::Segment(scan, up.X_WC * hint_C, params);
  out["dropped_nonfinite"] = seg.dropped_nonfinite;
  out["dropped_far"] = seg.dropped_far;
  if (seg.status != planner::PerceptionStatus::kOk) return finish(seg.status, seg.message);
  const planner::Observation& obs = seg.observation;
  const Eigen::Vector4d& plane = obs.table_plane_W;
  out["table"] = {{"plane_W", {plane(0), plane(1), plane(2), plane(3)}},
                  {"inliers", obs.table_W.size()}};
  out["target"] = {{"points", obs.target_W.size()}, {"centroid_W", Vec(Centroid(obs.target_W))}};
  json obstacles = json::array();
  for (std::size_t k = 0; k < obs.obstacle_clusters.size(); ++k) {
    std::vector<Eigen::Vector3d> pts;
    for (const int i : obs.obstacle_clusters[k]) pts.push_back(obs.obstacle_W[i]);
    obstacles.push_back({{"points", pts.size()},
                         {"centroid_W", Vec(Centroid(pts))},
                         {"primitive", Primitive(obs.primitives[k])}});
  }
  out["obstacles"] = obstacles;

  const planner::HypothesisSet set = planner::GenerateHypotheses(obs, db, params);
  json fitness = json::object();
  for (std::size_t c = 0; c < db.classes().size(); ++c) {
    fitness[db.classes()[c].name] =
        set.class_fitness_m.empty() ? nullptr : json(set.class_fitness_m[c]);
  }
  out["class_fitness_m"] = fitness;
  json candidates = json::array();
  for (const int c : set.candidate_classes) candidates.push_back(db.classes()[c].name);
  out["candidates"] = candidates;
  json hypotheses = json::array();
  for (const planner::Hypothesis& h : set.hypotheses) {
    hypotheses.push_back({{"class", h.class_name},
                          {"stable_pose", h.stable_pose_index},
                          {"symmetric_pose", h.symmetric_pose_index},
                          {"fitness_m", h.fitness_m},
                          {"p", h.p},
                          {"X_WO", Matrix(h.X_WO)},
                          {"X_CO", Matrix(X_CW * h.X_WO)}});
  }
  out["hypotheses"] = hypotheses;
  // The picture is drawn in W (z up) and written before the JSON, so that a finished JSON
  // means both are there.
  if (!o.png.empty()) WritePerceptionPicture(o.png, obs, set, db);
  return finish(set.status, set.message);
}

}  // namespace

void AddPerceiveCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "perceive",
      "segment a PCD cloud, fit obstacle primitives, register the object database to the target "
      "and write the hypotheses as JSON");
  sub->add_option("--cloud", options->cloud, "PCD file (any frame; organised or not)")->required();
  sub->add_option("--hint", options->hint, "x,y,z of a point on the target, in the cloud's frame")
      ->required();
  sub->add_option("--sensor-origin", options->sensor_origin,
                  "x,y,z of the sensor in the cloud's frame (default 0,0,0: an optical frame)");
  sub->add_option("--frame-up", options->frame_up,
                  "auto (the dominant plane is the table) or x,y,z: up in the cloud's frame");
  sub->add_option("--params", options->params, "YAML file of perception parameters");
  sub->add_option("--db", options->db, "object database directory (default assets/objects)");
  sub->add_option("--out", options->out, "JSON result file")->required();
  sub->add_option("--png", options->png,
                  "also draw the result: cloud, table plane, clusters, primitives, best fits");
  sub->callback([options, &action] { action = [options] { return Run(*options); }; });
}

}  // namespace vantage::tools
