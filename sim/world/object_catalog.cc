#include "sim/world/object_catalog.h"

#include <stdexcept>

#include "sim/core/mesh_io.h"

namespace vantage::sim {
namespace {

// A mesh moved up by `dz`, so that a shape centred at the origin rests on z = 0.
std::shared_ptr<const TriangleMesh> Raised(TriangleMesh mesh, double dz) {
  for (Eigen::Vector3d& p : mesh.vertices_M) p.z() += dz;
  return std::make_shared<const TriangleMesh>(std::move(mesh));
}

CatalogObject Shape(const char* name, std::shared_ptr<const TriangleMesh> mesh, double mass_kg,
                    std::array<float, 4> rgba) {
  CatalogObject model;
  model.class_name = name;
  model.mesh = std::move(mesh);
  model.mass_kg = mass_kg;
  model.rgba = rgba;
  return model;
}

}  // namespace

ObjectCatalog ObjectCatalog::TestShapes() {
  ObjectCatalog catalog;
  catalog.Add(Shape("test_box", Raised(MakeBoxMesh(Eigen::Vector3d(0.06, 0.06, 0.12)), 0.06), 0.2,
                    {0.85F, 0.35F, 0.25F, 1.0F}));
  catalog.Add(Shape("test_flat_box", Raised(MakeBoxMesh(Eigen::Vector3d(0.12, 0.08, 0.04)), 0.02),
                    0.15, {0.3F, 0.6F, 0.85F, 1.0F}));
  catalog.Add(Shape("test_cylinder", Raised(MakeCylinderMesh(0.035, 0.11, 24), 0.055), 0.25,
                    {0.35F, 0.75F, 0.35F, 1.0F}));
  catalog.Add(Shape("test_short_cylinder", Raised(MakeCylinderMesh(0.045, 0.05, 24), 0.025), 0.2,
                    {0.9F, 0.8F, 0.3F, 1.0F}));
  return catalog;
}

ObjectCatalog ObjectCatalog::FromDatabase(const planner::ObjectDatabase& database) {
  ObjectCatalog catalog;
  for (const planner::ObjectClass& object_class : database.classes()) {
    CatalogObject model;
    model.class_name = object_class.name;
    model.mass_kg = object_class.mass_kg;
    try {
      model.mesh = std::make_shared<const TriangleMesh>(LoadMesh(object_class.mesh_file));
      for (const std::filesystem::path& piece : object_class.decomposition_files) {
        model.convex_pieces.push_back(std::make_shared<const TriangleMesh>(LoadMesh(piece)));
      }
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("object class '" + object_class.name + "': " + e.what());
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
