#include "sim/world/object_catalog.h"

#include <numbers>
#include <stdexcept>

#include "sim/core/mesh_io.h"

namespace vantage::sim {
namespace {

// A mesh moved up by `dz`, so that a shape centred at the origin rests on z = 0.
std::shared_ptr<const TriangleMesh> Raised(TriangleMesh mesh, double dz) {
  for (Eigen::Vector3d& p : mesh.vertices_M) p.z() += dz;
  return std::make_shared<const TriangleMesh>(std::move(mesh));
}

// A resting pose: O turned by `angle_rad` about `axis` (of P), its origin `z_m` above the plane.
planner::StablePose Resting(const Eigen::Vector3d& axis, double angle_rad, double z_m,
                            double probability) {
  planner::StablePose pose;
  pose.R_PO = Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
  pose.z_m = z_m;
  pose.probability = probability;
  return pose;
}

CatalogObject Shape(const char* name, std::shared_ptr<const TriangleMesh> mesh, double mass_kg,
                    std::array<float, 4> rgba, std::vector<planner::StablePose> stable_poses) {
  CatalogObject model;
  model.class_name = name;
  model.mesh = std::move(mesh);
  model.mass_kg = mass_kg;
  model.rgba = rgba;
  model.stable_poses = std::move(stable_poses);
  return model;
}

}  // namespace

ObjectCatalog ObjectCatalog::TestShapes() {
  ObjectCatalog catalog;
  const double quarter = 0.5 * std::numbers::pi;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  // A quarter turn about x puts the -y face down, about y the +x face; O's origin (the centre
  // of the base face) then lies half that extent above the plane.
  catalog.Add(Shape("test_box", Raised(MakeBoxMesh(Eigen::Vector3d(0.06, 0.06, 0.12)), 0.06), 0.2,
                    {0.85F, 0.35F, 0.25F, 1.0F},
                    {Resting(x, 0.0, 0.0, 0.25), Resting(x, quarter, 0.03, 0.75)}));
  catalog.Add(Shape("test_flat_box", Raised(MakeBoxMesh(Eigen::Vector3d(0.12, 0.08, 0.04)), 0.02),
                    0.15, {0.3F, 0.6F, 0.85F, 1.0F},
                    {Resting(x, 0.0, 0.0, 0.8), Resting(x, quarter, 0.04, 0.15),
                     Resting(y, quarter, 0.06, 0.05)}));
  catalog.Add(Shape("test_cylinder", Raised(MakeCylinderMesh(0.035, 0.11, 24), 0.055), 0.25,
                    {0.35F, 0.75F, 0.35F, 1.0F},
                    {Resting(x, 0.0, 0.0, 0.4), Resting(x, quarter, 0.035, 0.6)}));
  catalog.Add(Shape("test_short_cylinder", Raised(MakeCylinderMesh(0.045, 0.05, 24), 0.025), 0.2,
                    {0.9F, 0.8F, 0.3F, 1.0F}, {Resting(x, 0.0, 0.0, 1.0)}));
  return catalog;
}

ObjectCatalog ObjectCatalog::FromDatabase(const planner::ObjectDatabase& database) {
  ObjectCatalog catalog;
  for (const planner::ObjectClass& object_class : database.classes()) {
    CatalogObject model;
    model.class_name = object_class.name;
    model.mass_kg = object_class.mass_kg;
    model.stable_poses = object_class.stable_poses;
    model.com_O = object_class.com_O;
    try {
      model.mesh = std::make_shared<const TriangleMesh>(LoadMesh(object_class.mesh_file));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("object class '" + object_class.name + "': " + e.what());
    }
    if (!object_class.decomposition_files.empty()) {
      model.piece_files =
          std::make_shared<const LazyPieces>(object_class.name, object_class.decomposition_files);
    }
    // A stable colour per class, from its position in the (sorted) database.
    const std::size_t i = catalog.models_.size();
    static constexpr std::array<std::array<float, 4>, 6> kPalette = {{
        {0.85F, 0.35F, 0.25F, 1.0F},
        {0.3F, 0.6F, 0.85F, 1.0F},
        {0.35F, 0.75F, 0.35F, 1.0F},
        {0.9F, 0.8F, 0.3F, 1.0F},
        {0.7F, 0.45F, 0.8F, 1.0F},
        {0.95F, 0.6F, 0.2F, 1.0F},
    }};
    model.rgba = kPalette[i % kPalette.size()];
    catalog.Add(std::move(model));
  }
  return catalog;
}

LazyPieces::LazyPieces(std::string class_name, std::vector<std::filesystem::path> files)
    : class_name_(std::move(class_name)), files_(std::move(files)) {}

const std::vector<std::shared_ptr<const TriangleMesh>>& LazyPieces::Get() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!loaded_) {
    std::vector<std::shared_ptr<const TriangleMesh>> pieces;
    pieces.reserve(files_.size());
    try {
      for (const std::filesystem::path& file : files_) {
        pieces.push_back(std::make_shared<const TriangleMesh>(LoadMesh(file)));
      }
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("object class '" + class_name_ + "': " + e.what());
    }
    pieces_ = std::move(pieces);
    loaded_ = true;
  }
  return pieces_;
}

bool LazyPieces::loaded() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return loaded_;
}

void ObjectCatalog::LoadAllPieces() const {
  for (const CatalogObject& model : models_) model.ConvexPieces();
}

void ObjectCatalog::Add(CatalogObject model) {
  if (Contains(model.class_name)) {
    throw std::invalid_argument("object class '" + model.class_name +
                                "' is already in the catalog");
  }
  if (!model.mesh || model.mesh->empty() || !(model.mass_kg > 0.0)) {
    throw std::invalid_argument("object class '" + model.class_name +
                                "' needs a mesh and a positive mass");
  }
  models_.push_back(std::move(model));
}

const CatalogObject& ObjectCatalog::Find(std::string_view class_name) const {
  for (const CatalogObject& model : models_) {
    if (model.class_name == class_name) return model;
  }
  std::string known;
  for (const CatalogObject& model : models_)
    known += (known.empty() ? "" : ", ") + model.class_name;
  throw std::runtime_error("unknown object class '" + std::string(class_name) +
                           "' (known: " + (known.empty() ? "none" : known) + ")");
}

bool ObjectCatalog::Contains(std::string_view class_name) const {
  for (const CatalogObject& model : models_) {
    if (model.class_name == class_name) return true;
  }
  return false;
}

std::vector<std::string> ObjectCatalog::names() const {
  std::vector<std::string> out;
  for (const CatalogObject& model : models_) out.push_back(model.class_name);
  return out;
}

}  // namespace vantage::sim
