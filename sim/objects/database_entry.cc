#include "sim/objects/database_entry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/point_grid.h"
#include "sim/core/mesh_io.h"
#include "sim/objects/grasps.h"
#include "sim/objects/mesh_tools.h"
#include "sim/objects/stable_poses.h"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;

std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  std::string s = buf;
  // "-0.000" and "0.000" are the same number; write it one way.
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string Vec(const Eigen::VectorXd& v, int digits) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i], digits);
  return s + "]";
}

std::string Quoted(const std::string& text) {
  std::string s = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') s += '\\';
    s += ch;
  }
  return s + "\"";
}

Eigen::Vector4d Wxyz(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0 || (q.w() == 0.0 && q.x() < 0.0)) q.coeffs() = -q.coeffs();
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

// The symmetry of the whole object: the motions every label of the cloud is invariant under.
struct WholeSymmetry {
  std::optional<Eigen::Vector3d> revolution_axis_O;
  Eigen::Vector3d point_O = Eigen::Vector3d::Zero();
  int nfold_order = 0;
  Eigen::Vector3d nfold_axis_O = Eigen::Vector3d::UnitZ();
};

WholeSymmetry WholeObjectSymmetry(const ObjectModel& model, const planner::TemplateCloud& cloud) {
  std::vector<const planner::SymmetryDef*> used;
  for (const auto& s : model.symmetries) {
    if (std::find(cloud.label.begin(), cloud.label.end(), s.label) != cloud.label.end()) {
      used.push_back(&s);
    }
  }
  WholeSymmetry whole;
  if (used.empty()) return whole;
  const Eigen::Vector3d axis = used.front()->axis_O.normalized();
  const Eigen::Vector3d point = used.front()->point_O;
  int order = 0;  // 0: every used label is a revolution
  for (const planner::SymmetryDef* s : used) {
    if (s->type == planner::SymmetryType::kNone) return whole;
    const Eigen::Vector3d offset = s->point_O - point;
    if ((s->axis_O.normalized() - axis).norm() > 1e-9 ||
        (offset - offset.dot(axis) * axis).norm() > 1e-9) {
      return whole;
    }
    if (s->type == planner::SymmetryType::kNFold) order = std::gcd(order, s->order);
  }
  if (order == 0) {
    whole.revolution_axis_O = axis;
    whole.point_O = point;
  } else if (order >= 2) {
    whole.nfold_order = order;
    whole.nfold_axis_O = axis;
    whole.point_O = point;
  }
  return whole;
}

// The model's parts merged into one mesh, with which part each merged triangle came from and a
// ray caster per part (a point of one shell buried in another is not surface).
struct MergedParts {
  std::vector<std::uint32_t> first_triangle;  // per part, in the merged mesh; then the total
  std::vector<MeshRaycaster> part_rays;

  std::size_t PartOf(std::uint32_t triangle) const {
    std::size_t i = 0;
    while (i + 1 < first_triangle.size() && triangle >= first_triangle[i + 1]) ++i;
    return i;
  }
  bool InsideOther(const Eigen::Vector3d& p, std::size_t part) const {
    for (std::size_t k = 0; k < part_rays.size(); ++k) {
      if (k != part && part_rays[k].Inside(p)) return true;
    }
    return false;
  }
};

// Checks every part and merges them into `entry`'s mesh; fills its centre of mass and extent.
MergedParts MergeParts(const ObjectModel& model, DatabaseEntry& entry) {
  if (model.parts.empty()) throw std::runtime_error(model.name + ": the model has no parts");
  MergedParts merged;
  for (const ObjectPart& part : model.parts) {
    CheckClosedManifold(part.mesh, model.name + " " + part.name);
    merged.first_triangle.push_back(static_cast<std::uint32_t>(entry.mesh.triangles.size()));
    AppendMesh(part.mesh, entry.mesh);
  }
  merged.first_triangle.push_back(static_cast<std::uint32_t>(entry.mesh.triangles.size()));
  entry.com_O = ComputeMassProperties(entry.mesh).com_M;
  const auto box = BoundingBox(entry.mesh);
  entry.extent_m = box[1] - box[0];
  for (const ObjectPart& part : model.parts) merged.part_rays.emplace_back(part.mesh);
  return merged;
}

// Dense, uniformly random samples of the real surface (shell faces buried in another shell
// are not surface), triangles numbered in the merged mesh. Seeded by the model's name.
std::vector<SurfacePoint> SampleDenseSurface(const ObjectModel& model, const MergedParts& merged,
                                             const EntryOptions& options) {
  std::mt19937_64 rng(SeedFromString(model.name));
  std::vector<SurfacePoint> dense;
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    const double area = SurfaceArea(model.parts[i].mesh);
    const auto count = static_cast<std::size_t>(
        std::ceil(2.0 * area / (options.dense_spacing_m * options.dense_spacing_m)));
    for (SurfacePoint sp : SampleSurface(model.parts[i].mesh, count, rng)) {
      if (merged.InsideOther(sp.p_M, i)) continue;
      sp.triangle += merged.first_triangle[i];
      dense.push_back(sp);
    }
  }
  if (dense.empty()) throw std::runtime_error(model.name + ": no surface to sample");
  return dense;
}

// The template cloud: an even subset of the dense sample (random sequential adsorption covers
// about 0.7/s² per unit area), labelled by part or by the model's labeler.
planner::TemplateCloud MakeTemplateCloud(const ObjectModel& model, const MergedParts& merged,
                                         const std::vector<SurfacePoint>& dense,
                                         const EntryOptions& options) {
  double visible_area = 0.0;
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    visible_area += SurfaceArea(model.parts[i].mesh);
  }
  const double spacing = std::sqrt(0.697 * visible_area / options.template_points);
  planner::TemplateCloud cloud;
  for (const SurfacePoint& sp : ThinEvenly(dense, spacing)) {
    cloud.p_O.push_back(sp.p_M);
    cloud.n_O.push_back(sp.n_M);
    int label = model.parts[merged.PartOf(sp.triangle)].label;
    if (model.labeler) label = model.labeler(sp.p_M, sp.n_M);
    cloud.label.push_back(label);
  }
  return cloud;
}

// A rotation as object.yaml holds it (a unit quaternion rounded to 6 digits).
Eigen::Matrix3d AsWritten(const Eigen::Matrix3d& R) {
  const Eigen::Vector4d q = Wxyz(R);
  return Eigen::Quaterniond(std::stod(Num(q[0], 6)), std::stod(Num(q[1], 6)),
                            std::stod(Num(q[2], 6)), std::stod(Num(q[3], 6)))
      .normalized()
      .toRotationMatrix();
}

// Drops every candidate pose in Bullet, as object.yaml will hold it (rounded) and robustly
// (WorstDrop). Per candidate: where its down direction ended when the object rolled away, or
// nothing when it stayed; a note per pose that rolled.
std::vector<std::optional<Eigen::Vector3d>> DropCheck(const ObjectModel& model,
                                                      const DatabaseEntry& entry,
                                                      const WholeSymmetry& whole,
                                                      std::vector<planner::StablePose>& candidates,
                                                      std::vector<std::string>& notes) {
  std::vector<TriangleMesh> pieces;
  for (const ObjectPart& part : model.parts) {
    pieces.insert(pieces.end(), part.convex_pieces.begin(), part.convex_pieces.end());
  }
  std::vector<std::optional<Eigen::Vector3d>> rolled_to(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    planner::StablePose& pose = candidates[i];
    pose.R_PO = AsWritten(pose.R_PO);
    pose.z_m = std::stod(Num(pose.z_m, 5));
    const DropResult drop =
        WorstDrop(pieces, entry.com_O, model.mass_kg, pose, whole.revolution_axis_O);
    if (drop.tilt_error_rad > kStablePoseTolerance_rad) {
      rolled_to[i] = drop.final_down_O;
      char note[200];
      std::snprintf(note, sizeof(note),
                    "dropped a stable pose (probability %.3f, z %.4f m): in Bullet it ended "
                    "%.1f deg away",
                    pose.probability, pose.z_m, drop.tilt_error_rad * 180.0 / 3.14159265358979);
      notes.push_back(note);
    }
  }
  return rolled_to;
}

// The poses that stayed, most probable first. A pose that rolled hands its probability to the
// pose it rolled into (if it is one of the others, within 3°), else the probability is lost and
// the rest renormalised.
std::vector<planner::StablePose> KeepStablePoses(
    const std::string& name, const std::vector<planner::StablePose>& candidates,
    const std::vector<std::optional<Eigen::Vector3d>>& rolled_to, const WholeSymmetry& whole) {
  const auto down_of = [](const planner::StablePose& p) {
    return Eigen::Vector3d(p.R_PO.transpose() * -Eigen::Vector3d::UnitZ());
  };
  std::vector<double> probability(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    probability[i] = rolled_to[i] ? 0.0 : candidates[i].probability;
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!rolled_to[i]) continue;
    std::optional<std::size_t> into;
    double best = 3.0 * 3.14159265358979 / 180.0;
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      if (rolled_to[j]) continue;
      const Eigen::Vector3d d = down_of(candidates[j]);
      const double apart =
          whole.revolution_axis_O
              ? std::abs(
                    std::acos(std::clamp(d.dot(*whole.revolution_axis_O), -1.0, 1.0)) -
                    std::acos(std::clamp(rolled_to[i]->dot(*whole.revolution_axis_O), -1.0, 1.0)))
              : std::acos(std::clamp(d.dot(*rolled_to[i]), -1.0, 1.0));
      if (apart < best) {
        best = apart;
        into = j;
      }
    }
    if (into) probability[*into] += candidates[i].probability;
  }
  std::vector<planner::StablePose> kept_poses;
  double kept = 0.0;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (rolled_to[i]) continue;
    kept_poses.push_back(candidates[i]);
    kept_poses.back().probability = probability[i];
    kept += probability[i];
  }
  if (kept_poses.empty()) {
    throw std::runtime_error(name + ": no stable pose survived the Bullet drop check");
  }
  for (planner::StablePose& pose : kept_poses) pose.probability /= kept;
  std::stable_sort(kept_poses.begin(), kept_poses.end(),
                   [](const planner::StablePose& a, const planner::StablePose& b) {
                     return a.probability > b.probability;
                   });
  return kept_poses;
}

// Stable poses, each checked by a drop in Bullet.
std::vector<planner::StablePose> CheckedStablePoses(const ObjectModel& model,
                                                    const EntryOptions& options,
                                                    DatabaseEntry& entry) {
  const WholeSymmetry whole = WholeObjectSymmetry(model, entry.cloud);
  StablePoseOptions pose_options;
  pose_options.directions = options.drop_directions;
  pose_options.min_probability = options.min_pose_probability;
  pose_options.revolution_axis_O = whole.revolution_axis_O;
  pose_options.axis_point_O = whole.point_O;
  pose_options.nfold_order = whole.nfold_order;
  pose_options.nfold_axis_O = whole.nfold_axis_O;
  std::vector<planner::StablePose> candidates =
      ComputeStablePoses(entry.mesh, entry.com_O, pose_options);
  const std::vector<std::optional<Eigen::Vector3d>> rolled_to =
      DropCheck(model, entry, whole, candidates, entry.notes);
  return KeepStablePoses(model.name, candidates, rolled_to, whole);
}

// Whether the gripper of `g` stays clear of the table in `pose`, checked on the values
// object.yaml will hold (so the loaded file agrees with the check).
bool UsableIn(const planner::Grasp& g, const planner::StablePose& pose,
              const EntryOptions& options) {
  planner::Grasp written = g;
  written.X_OG.linear() = AsWritten(g.X_OG.linear());
  for (int k = 0; k < 3; ++k) {
    written.X_OG.translation()[k] = std::stod(Num(g.X_OG.translation()[k], 5));
  }
  written.opening_m = std::stod(Num(g.opening_m, 4));
  return GripperClearanceAbovePlane(written, pose.X_PO(), options.grasp_approach_m) >=
         options.table_clearance_m;
}

void NameGrasps(std::vector<planner::Grasp>& grasps) {
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    grasps[i].name = (i < 10 ? "g0" : "g") + std::to_string(i);
  }
}

// The grasps (spread out over the dense sample; more for a stable pose they serve poorly) and,
// per stable pose, the grasps usable in it.
void AddGrasps(const ObjectModel& model, const MergedParts& merged,
               const std::vector<SurfacePoint>& dense, const EntryOptions& options,
               DatabaseEntry& entry) {
  std::vector<Eigen::Vector3d> dense_points;
  dense_points.reserve(dense.size());
  for (const SurfacePoint& sp : dense) dense_points.push_back(sp.p_M);
  // Vertices too: thin features (a rim) must not slip between samples.
  dense_points.insert(dense_points.end(), entry.mesh.vertices_M.begin(),
                      entry.mesh.vertices_M.end());
  const common::PointGrid grid(dense_points, 0.01);
  const MeshRaycaster rays(entry.mesh);
  GraspTarget target;
  target.mesh = &entry.mesh;
  target.rays = &rays;
  target.dense = &grid;
  if (model.parts.size() > 1) {
    target.on_surface = [&](const Eigen::Vector3d& p, std::uint32_t triangle) {
      return !merged.InsideOther(p, merged.PartOf(triangle));
    };
  }
  GraspOptions grasp_options;
  grasp_options.max_grasps = options.max_grasps;
  const std::vector<FoundGrasp> found =
      FindGrasps(target, ThinEvenly(dense, grasp_options.contact_spacing_m), grasp_options);
  entry.grasps = SpreadGrasps(found, options.max_grasps);
  NameGrasps(entry.grasps);
  if (entry.grasps.empty()) entry.notes.push_back("no grasp fits the PR2 gripper");

  // Per stable pose, the grasps whose gripper stays clear of the table.
  entry.grasp_approach_m = options.grasp_approach_m;
  const auto count_usable = [&](const planner::StablePose& pose) {
    return static_cast<int>(
        std::count_if(entry.grasps.begin(), entry.grasps.end(),
                      [&](const auto& g) { return UsableIn(g, pose, options); }));
  };
  // A pose the spread-out grasps serve poorly gets more, chosen among the grasps usable in it
  // (appended, so the first max_grasps stay as they are).
  // The candidates for those include every contact depth up to the pads' tips (a low rim is
  // pinched by the fingertips, the gripper held high enough to clear the table).
  std::vector<FoundGrasp> table_found;
  for (const planner::StablePose& pose : entry.stable_poses) {
    const int need = options.min_usable_grasps - count_usable(pose);
    if (need <= 0) continue;
    if (table_found.empty()) {
      GraspOptions tips = grasp_options;
      tips.contact_depths_m = {0.0, 0.006, 0.012};
      tips.keep_every_depth = true;
      table_found = FindGrasps(target, ThinEvenly(dense, tips.contact_spacing_m), tips);
    }
    std::vector<FoundGrasp> pool;
    for (const FoundGrasp& f : table_found) {
      if (UsableIn(f.grasp, pose, options)) pool.push_back(f);
    }
    for (const planner::Grasp& g : SpreadGrasps(pool, need, entry.grasps)) {
      entry.grasps.push_back(g);
    }
  }
  NameGrasps(entry.grasps);
  for (std::size_t i = 0; i < entry.stable_poses.size(); ++i) {
    planner::StablePose& pose = entry.stable_poses[i];
    for (std::size_t g = 0; g < entry.grasps.size(); ++g) {
      if (UsableIn(entry.grasps[g], pose, options)) {
        pose.grasp_indices.push_back(static_cast<int>(g));
      }
    }
    if (pose.grasp_indices.empty() && !entry.grasps.empty()) {
      char note[160];
      std::snprintf(note, sizeof(note),
                    "no grasp is usable in stable pose %zu (probability %.3f): every gripper "
                    "would cut the table",
                    i, pose.probability);
      entry.notes.push_back(note);
    }
  }
}

}  // namespace

bool IsClassName(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
  });
}

DatabaseEntry BuildDatabaseEntry(ObjectModel model, const EntryOptions& options) {
  DatabaseEntry entry;
  const MergedParts merged = MergeParts(model, entry);
  const std::vector<SurfacePoint> dense = SampleDenseSurface(model, merged, options);
  entry.cloud = MakeTemplateCloud(model, merged, dense, options);
  entry.stable_poses = CheckedStablePoses(model, options, entry);
  AddGrasps(model, merged, dense, options, entry);
  if (options.verbose) {
    for (const std::string& note : entry.notes) std::cerr << model.name << ": " << note << "\n";
  }
  entry.model = std::move(model);
  return entry;
}

void WriteDatabaseEntry(const DatabaseEntry& entry, const fs::path& class_dir) {
  fs::create_directories(class_dir / "convex");
  const ObjectModel& m = entry.model;
  std::vector<std::string> piece_files;
  int index = 0;
  for (const ObjectPart& part : m.parts) {
    for (const TriangleMesh& piece : part.convex_pieces) {
      char name[32];
      std::snprintf(name, sizeof(name), "convex/piece_%02d.obj", index++);
      WriteObj(piece, (class_dir / name).string(),
               m.name + " convex piece of the " + part.name + ", in O, metres");
      piece_files.push_back(name);
    }
  }
  for (const fs::directory_entry& f : fs::directory_iterator(class_dir / "convex")) {
    const std::string rel = "convex/" + f.path().filename().string();
    if (std::find(piece_files.begin(), piece_files.end(), rel) == piece_files.end()) {
      fs::remove(f.path());
    }
  }
  WriteObj(entry.mesh, (class_dir / "mesh.obj").string(),
           m.name +
               ": closed shells (body and handles), in O (z up, origin at the centre of "
               "the resting face), metres");
  planner::WriteTemplateCloud(entry.cloud, class_dir / "template.pcd");

  std::string y;
  y += "# vantage object database entry. Written by `vantage objects generate|import`; do not\n";
  y += "# edit by hand (regenerate instead).\n";
  y += "# Frame O: z up when resting on its base, origin at the centre of the resting face, m.\n";
  y += "# template.pcd: points x y z, outward normals normal_x normal_y normal_z, and label:\n";
  y += "#   label 0 = body of revolution: its points are invariant under the motion given in\n";
  y += "#             `symmetry` (so if only these are seen, the rotation about axis_O is\n";
  y += "#             undetermined);\n";
  y += "#   label 1 = asymmetric part (a handle): type none, it pins the pose down.\n";
  y +=
      "# Stable pose on a table (top z = h): X_WO = ToIsometry(planar, h) * [R_PO, (0, 0, z_m)].\n";
  y += "# Grasps: X_OG of the PR2 gripper tool frame G (+x approach, y closing), opening in m.\n";
  y += "# usable_grasps of a stable pose: the grasps whose open gripper, at the grasp and along\n";
  y += "# the last " + Num(100.0 * entry.grasp_approach_m, 0) +
       " cm of its approach, stays clear of the table while the object rests in that pose.\n";
  y += "format_version: " + std::to_string(planner::kObjectFormatVersion) + "\n";
  y += "name: " + m.name + "\n";
  y += "description: " + Quoted(m.description) + "\n";
  y += "source: " + Quoted(m.source) + "\n";
  y += "extent_m: " + Vec(entry.extent_m, 4) + "\n";
  y += "mass_kg: " + Num(m.mass_kg, 3) + "\n";
  y += "com_O_m: " + Vec(entry.com_O, 5) + "\n";
  y += "mesh: mesh.obj\n";
  y += "decomposition:\n";
  for (const std::string& f : piece_files) y += "  - " + f + "\n";
  y += "template_cloud: template.pcd\n";
  y += "symmetry:\n";
  for (const planner::SymmetryDef& s : m.symmetries) {
    y += "  - label: " + std::to_string(s.label) + "\n";
    y += "    type: " + std::string(planner::ToString(s.type)) + "\n";
    if (s.type != planner::SymmetryType::kNone) {
      y += "    axis_O: " + Vec(s.axis_O, 6) + "\n";
      y += "    point_O: " + Vec(s.point_O, 5) + "\n";
    }
    if (s.type == planner::SymmetryType::kNFold)
      y += "    order: " + std::to_string(s.order) + "\n";
  }
  y += "stable_poses:\n";
  for (const planner::StablePose& p : entry.stable_poses) {
    y += "  - quaternion_PO_wxyz: " + Vec(Wxyz(p.R_PO), 6) + "\n";
    y += "    z_m: " + Num(p.z_m, 5) + "\n";
    y += "    probability: " + Num(p.probability, 4) + "\n";
    std::string usable;
    for (const int g : p.grasp_indices) {
      usable += (usable.empty() ? "" : ", ") + entry.grasps[static_cast<std::size_t>(g)].name;
    }
    y += "    usable_grasps: [" + usable + "]\n";
  }
  y += entry.grasps.empty() ? "grasps: []\n" : "grasps:\n";
  for (const planner::Grasp& g : entry.grasps) {
    y += "  - name: " + g.name + "\n";
    y += "    position_OG_m: " + Vec(g.X_OG.translation(), 5) + "\n";
    y += "    quaternion_OG_wxyz: " + Vec(Wxyz(g.X_OG.linear()), 6) + "\n";
    y += "    opening_m: " + Num(g.opening_m, 4) + "\n";
  }
  common::WriteFileAtomically(class_dir / "object.yaml", y);
}

fs::path InstallDatabaseEntry(const DatabaseEntry& entry, const fs::path& db_dir) {
  const std::string& name = entry.model.name;
  if (fs::exists(db_dir) && !fs::is_directory(db_dir)) {
    throw std::runtime_error(db_dir.string() + ": --db is not a directory");
  }
  const fs::path staging = db_dir / (".staging-" + name);
  const fs::path target = db_dir / name;
  std::error_code ignored;
  try {
    fs::remove_all(staging);
    fs::create_directories(staging);
    WriteDatabaseEntry(entry, staging / name);
    planner::LoadObjectClass(staging / name);  // the one loader must accept what we wrote
    if (fs::exists(target)) fs::rename(target, staging / "previous");
    fs::rename(staging / name, target);
  } catch (const std::exception& e) {
    // Put a moved-away previous class back before cleaning up.
    if (!fs::exists(target) && fs::exists(staging / "previous")) {
      fs::rename(staging / "previous", target, ignored);
    }
    fs::remove_all(staging, ignored);
    throw std::runtime_error(target.string() + ": not written: " + e.what());
  }
  fs::remove_all(staging, ignored);
  return target;
}

TriangleMesh LoadObjectMesh(const planner::ObjectClass& object_class) {
  const std::string what =
      object_class.mesh_file.string() + ": field 'mesh' of class '" + object_class.name + "'";
  TriangleMesh mesh;
  try {
    mesh = WeldVertices(LoadMesh(object_class.mesh_file), 0.0);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(what + ": " + e.what());
  }
  CheckClosedManifold(mesh, what);
  return mesh;
}

std::vector<TriangleMesh> LoadConvexPieces(const planner::ObjectClass& object_class) {
  std::vector<TriangleMesh> pieces;
  for (std::size_t i = 0; i < object_class.decomposition_files.size(); ++i) {
    const fs::path& file = object_class.decomposition_files[i];
    try {
      pieces.push_back(LoadMesh(file));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file.string() + ": field 'decomposition[" + std::to_string(i) +
                               "]' of class '" + object_class.name + "': " + e.what());
    }
  }
  return pieces;
}

}  // namespace vantage::sim
