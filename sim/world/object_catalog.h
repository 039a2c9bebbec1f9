#pragma once
/// @file
/// What the world needs to know of an object class: its surface mesh (for the laser and the
/// renderer), its convex pieces (for the dynamics) and its mass. Built from the object database
/// (planner/objects/object_database.h) or, for unit tests, from simple shapes made in code.
/// Frame O: z up when resting on its base, origin at the centre of the resting face.

#include <array>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/objects/object_database.h"
#include "sim/core/triangle_mesh.h"

namespace vantage::sim {

/// Convex pieces read from files the first time they are asked for (a class's dozens of piece
/// files cost more to read than an episode with a few of the classes spends on all the rest of
/// its setup). Thread-safe; copies of a CatalogObject share one.
class LazyPieces {
 public:
  explicit LazyPieces(std::string class_name, std::vector<std::filesystem::path> files);
  /// The pieces, read on the first call. @throws std::runtime_error naming the class and file
  /// when one cannot be read (and tries again on the next call).
  const std::vector<std::shared_ptr<const TriangleMesh>>& Get() const;
  bool loaded() const;
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::string class_name_;
  std::vector<std::filesystem::path> files_;
  mutable std::mutex mutex_;
  mutable bool loaded_ = false;
  mutable std::vector<std::shared_ptr<const TriangleMesh>> pieces_;
};

struct CatalogObject {
  std::string class_name;
  std::shared_ptr<const TriangleMesh> mesh;  ///< surface in O
  /// Convex pieces in O for the dynamics, given in code; ConvexPieces() is what to read.
  std::vector<std::shared_ptr<const TriangleMesh>> convex_pieces;
  /// Convex pieces still in files (FromDatabase); when set, they replace `convex_pieces`.
  std::shared_ptr<const LazyPieces> piece_files;
  /// The convex pieces (read from `piece_files` on first use); when empty, the convex hull of
  /// `mesh` is used. @throws std::runtime_error as LazyPieces::Get.
  const std::vector<std::shared_ptr<const TriangleMesh>>& ConvexPieces() const {
    return piece_files ? piece_files->Get() : convex_pieces;
  }
  double mass_kg = 0.1;
  /// Centre of mass in O (the database's); when unset, the mean of the dynamics hull's points.
  std::optional<Eigen::Vector3d> com_O;
  std::array<float, 4> rgba{0.8F, 0.5F, 0.2F, 1.0F};
  /// The ways the class rests on a plane, with their probabilities (the database's; for the
  /// test shapes, their faces). Objects are spawned in one of these (DropSpec::kStable).
  std::vector<planner::StablePose> stable_poses;
};

class ObjectCatalog {
 public:
  /// Boxes and cylinders built in code, for tests and for runs without a database:
  /// test_box (0.06 × 0.06 × 0.12 m, 0.2 kg), test_flat_box (0.12 × 0.08 × 0.04, 0.15 kg),
  /// test_cylinder (r 0.035, h 0.11, 0.25 kg), test_short_cylinder (r 0.045, h 0.05, 0.2 kg).
  /// Stable poses: the boxes on each pair of opposite faces, the tall cylinder upright or on
  /// its side, the short one upright (probabilities rough, by face area).
  static ObjectCatalog TestShapes();

  /// Every class of the database: `mesh_file` as the surface, `decomposition_files` as the
  /// convex pieces, `mass_kg`, `stable_poses`. The surface meshes are read here, the convex
  /// pieces when a world first needs them (LoadAllPieces reads them all now). @throws
  /// std::runtime_error naming the class and file when a surface mesh cannot be loaded.
  static ObjectCatalog FromDatabase(const planner::ObjectDatabase& database);

  /// Reads every class's convex pieces that are still in files (e.g. before forking workers
  /// whose worlds use the decomposition, WorldOptions::use_decomposition, and would each read
  /// them again). @throws std::runtime_error as LazyPieces::Get.
  void LoadAllPieces() const;

  /// Adds a model. @throws std::invalid_argument when the class name is taken or the model has
  /// no mesh or a non-positive mass.
  void Add(CatalogObject model);

  /// @throws std::runtime_error "unknown object class 'x' (known: ...)".
  const CatalogObject& Find(std::string_view class_name) const;
  bool Contains(std::string_view class_name) const;
  /// Class names in the order they were added.
  std::vector<std::string> names() const;
  bool empty() const { return models_.empty(); }

 private:
  std::vector<CatalogObject> models_;
};

}  // namespace vantage::sim
