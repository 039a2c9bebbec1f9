#include "sim/objects/importer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <memory>
#include <numbers>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "common/point_grid.h"
#include "sim/core/mesh_io.h"
#include "sim/objects/generator.h"
#include "sim/objects/mesh_tools.h"
#include "sim/objects/stable_poses.h"

namespace vantage::sim {
namespace {

std::string Format(double value) {
  std::ostringstream s;
  s << std::setprecision(4) << value;
  return s.str();
}

// Area centroid of the 2D convex hull of points (Andrew's monotone chain).
Eigen::Vector2d HullCentroid(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : pts) mean += p;
    return pts.empty() ? mean : Eigen::Vector2d(mean / static_cast<double>(pts.size()));
  }
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  double area = 0.0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const double w = a.x() * b.y() - b.x() * a.y();
    area += w;
    c += w * (a + b);
  }
  if (std::abs(area) < 1e-16) return hull.front();
  return c / (3.0 * area);
}

// Moves the mesh into O: the stable resting face most nearly facing −z down, origin at its
// centre.
TriangleMesh ToObjectFrame(const TriangleMesh& mesh, const std::string& what) {
  const Eigen::Vector3d com = ComputeMassProperties(mesh).com_M;
  StablePoseOptions options;
  options.min_probability = 0.0;
  options.directions = 1024;
  const std::vector<planner::StablePose> poses = ComputeStablePoses(mesh, com, options);
  if (poses.empty()) throw std::runtime_error(what + ": the mesh has no stable resting face");
  const planner::StablePose* best = &poses.front();
  double best_down = -2.0;
  for (const planner::StablePose& p : poses) {
    // The face's outward normal in the input frame is R_POᵀ·(−z); prefer the one facing −z.
    const double down =
        (p.R_PO.transpose() * -Eigen::Vector3d::UnitZ()).dot(-Eigen::Vector3d::UnitZ());
    if (down > best_down + 1e-12) {
      best_down = down;
      best = &p;
    }
  }
  TriangleMesh out = mesh;
  for (auto& v : out.vertices_M) v = best->R_PO * v;
  double z_min = 1e9;
  for (const auto& v : out.vertices_M) z_min = std::min(z_min, v.z());
  std::vector<Eigen::Vector2d> base;
  for (const auto& v : out.vertices_M) {
    if (v.z() < z_min + 2e-4) base.emplace_back(v.x(), v.y());
  }
  const Eigen::Vector2d centre = HullCentroid(base);
  for (auto& v : out.vertices_M) v -= Eigen::Vector3d(centre.x(), centre.y(), z_min);
  return out;
}

std::vector<TriangleMesh> SectorPieces(const TriangleMesh& mesh, const Axis& axis) {
  constexpr int kSectors = 8;
  constexpr int kBands = 3;
  const Eigen::Vector3d a = axis.axis_O.normalized();
  Eigen::Vector3d u =
      a.cross(std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  u.normalize();
  const Eigen::Vector3d v = a.cross(u);
  double h_min = 1e9;
  double h_max = -1e9;
  for (const auto& p : mesh.vertices_M) {
    h_min = std::min(h_min, (p - axis.point_O).dot(a));
    h_max = std::max(h_max, (p - axis.point_O).dot(a));
  }
  std::vector<std::vector<Eigen::Vector3d>> cells(kSectors * kBands);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d c =
        (mesh.vertices_M[t[0]] + mesh.vertices_M[t[1]] + mesh.vertices_M[t[2]]) / 3.0 -
        axis.point_O;
    const double angle = std::atan2(c.dot(v), c.dot(u)) + std::numbers::pi;
    const int sector =
        std::min(kSectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * kSectors));
    const double h = (c.dot(a) - h_min) / std::max(1e-9, h_max - h_min);
    const int band = std::clamp(static_cast<int>(h * kBands), 0, kBands - 1);
    for (const auto i : t) cells[sector * kBands + band].push_back(mesh.vertices_M[i]);
  }
  // Cells whose hull is flat (a planar face of a box, say) pool their points into one more
  // piece, so every triangle stays covered.
  std::vector<TriangleMesh> pieces;
  std::vector<Eigen::Vector3d> flat;
  const auto solid = [](const TriangleMesh& hull) {
    return hull.triangles.size() >= 4 && ComputeMassProperties(hull).volume_m3 > 1e-10;
  };
  for (const auto& cell : cells) {
    TriangleMesh hull = ConvexHullMesh(cell);
    if (solid(hull)) {
      pieces.push_back(std::move(hull));
    } else {
      flat.insert(flat.end(), cell.begin(), cell.end());
    }
  }
  if (!flat.empty()) {
    TriangleMesh hull = ConvexHullMesh(flat);
    if (solid(hull)) pieces.push_back(std::move(hull));
  }
  return pieces;
}

}  // namespace

MassFill ParseMassFill(const std::string& text) {
  if (text == "solid") return MassFill::kSolid;
  if (text == "shell") return MassFill::kShell;
  throw std::runtime_error("--fill: unknown fill '" + text + "' (expected solid or shell)");
}

Eigen::Matrix3d ParseUpAxis(const std::string& text) {
  // Rotations taking the named axis onto +z (right-handed, a quarter or half turn).
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const auto turn = [](double angle, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  };
  constexpr double kQuarter = std::numbers::pi / 2;
  if (text == "+z" || text == "z") return Eigen::Matrix3d::Identity();
  if (text == "-z") return turn(std::numbers::pi, x);
  if (text == "+y" || text == "y") return turn(kQuarter, x);  // y -> z
  if (text == "-y") return turn(-kQuarter, x);
  if (text == "+x" || text == "x") return turn(-kQuarter, y);  // x -> z
  if (text == "-x") return turn(kQuarter, y);
  throw std::runtime_error("--up: unknown axis '" + text + "' (expected +z, -z, +y, -y, +x or -x)");
}

SymmetryChoice ParseSymmetryChoice(const std::string& text) {
  SymmetryChoice c;
  if (text == "auto") return c;
  if (text == "none") {
    c.kind = SymmetryChoice::Kind::kNone;
    return c;
  }
  if (text == "revolution-z") {
    c.kind = SymmetryChoice::Kind::kRevolutionZ;
    return c;
  }
  if (text.rfind("n-fold:", 0) == 0) {
    const std::string n = text.substr(7);
    if (!n.empty() && n.size() < 4 && std::all_of(n.begin(), n.end(), ::isdigit)) {
      c.kind = SymmetryChoice::Kind::kNFold;
      c.order = std::stoi(n);
      if (c.order >= 2) return c;
    }
  }
  throw std::runtime_error("--symmetry: unknown symmetry '" + text +
                           "' (expected auto, none, revolution-z or n-fold:N with N >= 2)");
}

namespace {

// @throws std::runtime_error naming the option for a bad name, scale, mass, density or wall.
void CheckImportOptions(const ImportOptions& options) {
  if (!IsClassName(options.name)) {
    throw std::runtime_error("--name: '" + options.name +
                             "' is not a class name (lower-case letters, digits, '_', '-')");
  }
  const auto in_range = [](double v, double lo, double hi) {
    return std::isfinite(v) && v > lo && v <= hi;
  };
  if (!in_range(options.scale, 0.0, 1000.0)) {
    throw std::runtime_error("--scale: " + Format(options.scale) +
                             " is not a finite number in (0, 1000] (m per mesh unit)");
  }
  if (options.mass_kg != 0.0 && !in_range(options.mass_kg, 0.0, 50.0)) {
    throw std::runtime_error("--mass: " + Format(options.mass_kg) +
                             " kg is not a finite number in (0, 50]");
  }
  if (!in_range(options.density_kg_m3, 0.0, 25000.0)) {
    throw std::runtime_error("--density: " + Format(options.density_kg_m3) +
                             " kg/m^3 is not a finite number in (0, 25000]");
  }
  if (!in_range(options.wall_m, 0.0, 0.05)) {
    throw std::runtime_error("--wall: " + Format(options.wall_m) +
                             " m is not a finite number in (0, 0.05]");
  }
}

// Progress lines "import: STAGE (SECONDS s)", seconds since the import began, when `out` is set.
class ImportProgress {
 public:
  explicit ImportProgress(std::ostream* out) : out_(out) {}
  void operator()(const std::string& stage) const {
    if (out_ == nullptr) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    *out_ << "import: " << stage << " (" << Format(s) << " s)\n" << std::flush;
  }

 private:
  std::ostream* out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// The mesh read, scaled, turned up, checked (size, extent, a closed manifold after welding open
// seams) and put in frame O; with the count of folded duplicate triangles removed.
struct ReadMesh {
  TriangleMesh mesh;
  int folded = 0;
};

ReadMesh ReadImportMesh(const std::filesystem::path& mesh_file, const ImportOptions& options,
                        const ImportProgress& progress) {
  const std::string what = mesh_file.string();
  // Throws for missing, unreadable, empty, oversized meshes and NaN vertices.
  TriangleMesh loaded = LoadMesh(mesh_file, Eigen::Vector3d::Constant(options.scale));
  for (auto& v : loaded.vertices_M) v = options.R_up * v;
  progress("read " + std::to_string(loaded.triangles.size()) + " triangles");
  if (loaded.triangles.size() > kMaxImportTriangles) {
    throw std::runtime_error(what + ": " + std::to_string(loaded.triangles.size()) +
                             " triangles, more than the " + std::to_string(kMaxImportTriangles) +
                             " an import accepts (simplify the mesh first)");
  }
  const auto box = BoundingBox(loaded);
  const double largest = (box[1] - box[0]).maxCoeff();
  if (!(largest >= kMinImportExtent_m && largest <= kMaxImportExtent_m)) {
    throw std::runtime_error(what + ": its largest extent is " + Format(largest) +
                             " m after --scale " + Format(options.scale) +
                             ", outside the tabletop range [" + Format(kMinImportExtent_m) + ", " +
                             Format(kMaxImportExtent_m) + "] m (a mesh in mm needs --scale 0.001)");
  }
  if ((largest < 0.03 || largest > 0.6) && options.warnings != nullptr) {
    *options.warnings << "vantage: warning: " << what << ": largest extent " << Format(largest)
                      << " m is unusual for a tabletop object (0.03 to 0.6 m); check --scale\n";
  }
  // Scans split vertices along texture seams: close open seams by welding their vertices
  // (exact duplicates first, then within 1 µm); closed-up vertices are left alone.
  ReadMesh read;
  read.mesh = WeldOpenSeams(loaded, 0.0);
  read.folded = RemoveFoldedDuplicates(read.mesh);
  try {
    CheckClosedManifold(read.mesh, what);
  } catch (const std::runtime_error&) {
    read.mesh = WeldOpenSeams(read.mesh, 1e-6);
    CheckClosedManifold(read.mesh, what);
  }
  progress("checked a closed manifold");
  read.mesh = ToObjectFrame(read.mesh, what);
  progress("found the resting face");
  return read;
}

// Labels by neighbourhood (a point is invariant when most dense samples within 8 mm are): a
// template point takes the label of the nearest dense sample, by comparing its distance to
// the invariant ones with its distance to all.
std::function<int(const Eigen::Vector3d&, const Eigen::Vector3d&)> NeighbourhoodLabeler(
    const std::vector<Eigen::Vector3d>& dense, std::shared_ptr<common::PointGrid> surface,
    const Axis& axis, int order, double tol) {
  const std::vector<bool> flags =
      SmoothFlags(dense, InvariantPoints(dense, *surface, axis, order, tol), 0.008);
  std::vector<Eigen::Vector3d> invariant_points;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    if (flags[i]) invariant_points.push_back(dense[i]);
  }
  auto invariant = std::make_shared<common::PointGrid>(invariant_points, 0.005);
  return [surface, invariant](const Eigen::Vector3d& p, const Eigen::Vector3d&) {
    const common::PointGrid::Hit all = surface->Nearest(p, 0.02);
    const common::PointGrid::Hit yes = invariant->Nearest(p, 0.02);
    return (yes.index >= 0 && all.index >= 0 && yes.distance_m <= all.distance_m + 1e-12)
               ? kLabelRevolution
               : kLabelAsymmetric;
  };
}

// The mesh's symmetry (detected, or as `--symmetry` chose) and the labels it gives: its
// definitions and labeler go into `model`. A vertical axis is moved onto O's origin (with the
// mesh). Returns the axis, for the convex decomposition.
Axis AddSymmetry(const ImportOptions& options, TriangleMesh& mesh, ObjectModel& model) {
  // An even surface sample for symmetry tests.
  std::mt19937_64 rng(SeedFromString(options.name));
  const double area = SurfaceArea(mesh);
  const double spacing = 0.0025;
  std::vector<Eigen::Vector3d> dense;
  for (const SurfacePoint& sp :
       SampleSurface(mesh, static_cast<std::size_t>(2.0 * area / (spacing * spacing)), rng)) {
    dense.push_back(sp.p_M);
  }
  auto surface = std::make_shared<common::PointGrid>(dense, 0.005);
  const auto box = BoundingBox(mesh);
  const double radius = 0.5 * std::max(box[1].x() - box[0].x(), box[1].y() - box[0].y());
  const double tol = 0.004 + 0.02 * 2.0 * radius;

  planner::SymmetryDef body;
  body.label = kLabelRevolution;
  Axis axis;
  axis.axis_O = Eigen::Vector3d::UnitZ();
  axis.point_O = FitRevolutionAxis(dense, Eigen::Vector3d::UnitZ()).point_O;
  int order = 0;
  int rest_order = 0;
  switch (options.symmetry.kind) {
    case SymmetryChoice::Kind::kAuto: {
      const DetectedSymmetry found = DetectSymmetry(dense, *surface, tol);
      body.type = found.type;
      axis = found.axis;
      order = found.order;
      rest_order = found.rest_order;
      break;
    }
    case SymmetryChoice::Kind::kNone:
      body.type = planner::SymmetryType::kNone;
      break;
    case SymmetryChoice::Kind::kRevolutionZ:
      body.type = planner::SymmetryType::kRevolution;
      break;
    case SymmetryChoice::Kind::kNFold:
      body.type = planner::SymmetryType::kNFold;
      order = options.symmetry.order;
      break;
  }
  // A vertical symmetry axis passes through the centre of the resting face: put O's origin on
  // it (a scan's resting face is often only part of its foot ring, whose centroid is off).
  if (body.type != planner::SymmetryType::kNone && std::abs(axis.axis_O.z()) > 1.0 - 1e-6) {
    const Eigen::Vector3d shift(axis.point_O.x(), axis.point_O.y(), 0.0);
    for (auto& v : mesh.vertices_M) v -= shift;
    for (auto& p : dense) p -= shift;
    surface = std::make_shared<common::PointGrid>(dense, 0.005);
    axis.point_O -= shift;
  }
  if (body.type != planner::SymmetryType::kNone) {
    body.axis_O = axis.axis_O;
    body.point_O = axis.point_O;
    body.order = order;
  }
  model.symmetries.push_back(body);
  if (body.type != planner::SymmetryType::kNone) {
    planner::SymmetryDef rest;
    rest.label = kLabelAsymmetric;
    rest.type = planner::SymmetryType::kNone;
    if (rest_order >= 2) {  // e.g. a pot's two side handles
      rest.type = planner::SymmetryType::kNFold;
      rest.order = rest_order;
      rest.axis_O = axis.axis_O;
      rest.point_O = axis.point_O;
    }
    model.symmetries.push_back(rest);
    model.labeler = NeighbourhoodLabeler(dense, surface, axis, order, tol);
  }
  return axis;
}

}  // namespace

DatabaseEntry ImportMesh(const std::filesystem::path& mesh_file, const ImportOptions& options) {
  CheckImportOptions(options);
  const ImportProgress progress(options.progress);
  ReadMesh read = ReadImportMesh(mesh_file, options, progress);
  TriangleMesh& mesh = read.mesh;

  ObjectModel model;
  model.name = options.name;
  model.description = "imported from " + mesh_file.filename().string();
  model.source = "imported mesh " + mesh_file.string() + " (vantage objects import)";
  const Axis axis = AddSymmetry(options, mesh, model);
  progress("symmetry and labels");
  ObjectPart part;
  part.name = "mesh";
  part.label = 0;
  part.mesh = mesh;
  part.convex_pieces = SectorPieces(mesh, axis);
  progress("convex decomposition");
  // A shell's mass: area × wall × density (thin walls; the 0.18 kg pitcher weighed 6.1 kg as a
  // ceramic solid).
  model.mass_kg = options.mass_kg > 0.0 ? options.mass_kg
                  : options.fill == MassFill::kShell
                      ? SurfaceArea(mesh) * options.wall_m * options.density_kg_m3
                      : ComputeMassProperties(mesh).volume_m3 * options.density_kg_m3;
  model.parts.push_back(std::move(part));
  if (read.folded > 0) {
    model.description +=
        " (" + std::to_string(read.folded) + " folded duplicate triangles removed on import)";
  }
  EntryOptions entry_options = options.entry;
  entry_options.verbose = options.verbose;
  DatabaseEntry entry = BuildDatabaseEntry(std::move(model), entry_options);
  progress("stable poses, template cloud and grasps");
  return entry;
}

}  // namespace vantage::sim
