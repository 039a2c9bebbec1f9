#include "sim/world/object_catalog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/core/mesh_io.h"
#include "sim/world/world.h"
#include "tests/sim/world/world_fixtures.h"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A scene holding one object of `class_name`, dropped onto the table.
Scene OneObject(const std::string& class_name) {
  Scene scene;
  scene.seed = 3;
  scene.objects.push_back({class_name + "_0", class_name, std::nullopt, std::nullopt});
  return scene;
}

WorldOptions WithPieces() {
  WorldOptions options;
  options.use_decomposition = true;
  return options;
}

// A copy of the committed object database in a fresh temporary folder.
fs::path CopyOfDatabase(const std::string& name) {
  const fs::path from = planner::DefaultObjectDatabaseDir();
  const fs::path to = fs::temp_directory_path() / ("vantage_catalog_test_" + name);
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
  return to;
}

TEST(ObjectCatalogTest, ConvexPiecesAreReadWhenAWorldFirstNeedsThem) {
  const fs::path dir = planner::DefaultObjectDatabaseDir();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no object database at " << dir;
  const planner::ObjectDatabase database = planner::ObjectDatabase::Load(dir);
  const ObjectCatalog catalog = ObjectCatalog::FromDatabase(database);
  for (const std::string& name : catalog.names()) {
    const CatalogObject& model = catalog.Find(name);
    ASSERT_TRUE(model.piece_files) << name;
    EXPECT_FALSE(model.piece_files->loaded()) << name;
  }
  const std::string built = database.classes().front().name;
  // The default dynamics (one hull of the surface mesh) reads no piece.
  World::Build(OneObject(built), catalog, testing::Pr2());
  EXPECT_FALSE(catalog.Find(built).piece_files->loaded());
  World::Build(OneObject(built), catalog, testing::Pr2(), WithPieces());
  for (const std::string& name : catalog.names()) {
    EXPECT_EQ(catalog.Find(name).piece_files->loaded(), name == built) << name;
  }
  // What was read is the database's pieces, in its order.
  const planner::ObjectClass& object_class = database.Find(built);
  const auto& pieces = catalog.Find(built).ConvexPieces();
  ASSERT_EQ(pieces.size(), object_class.decomposition_files.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const TriangleMesh direct = LoadMesh(object_class.decomposition_files[i]);
    EXPECT_EQ(pieces[i]->vertices_M, direct.vertices_M) << i;
  }
  // Copies share what was read; LoadAllPieces reads the rest.
  const CatalogObject copy = catalog.Find(built);
  EXPECT_EQ(&copy.ConvexPieces(), &pieces);
  catalog.LoadAllPieces();
  for (const std::string& name : catalog.names()) {
    EXPECT_TRUE(catalog.Find(name).piece_files->loaded()) << name;
    EXPECT_FALSE(catalog.Find(name).ConvexPieces().empty()) << name;
  }
}

TEST(ObjectCatalogTest, ABrokenPieceFileIsNamedWhenTheWorldNeedsIt) {
  if (!fs::is_directory(planner::DefaultObjectDatabaseDir())) GTEST_SKIP() << "no database";
  const fs::path dir = CopyOfDatabase("broken_piece");
  const planner::ObjectDatabase database = planner::ObjectDatabase::Load(dir);
  const planner::ObjectClass& broken = database.classes().front();
  const planner::ObjectClass& intact = database.classes().back();
  ASSERT_NE(broken.name, intact.name);
  ASSERT_FALSE(broken.decomposition_files.empty());
  const fs::path piece = broken.decomposition_files.front();
  std::ofstream(piece, std::ios::trunc) << "this is not a mesh\n";
  const ObjectCatalog catalog = ObjectCatalog::FromDatabase(database);
  // Scenes without the broken class never read its pieces.
  EXPECT_NO_THROW(World::Build(OneObject(intact.name), catalog, testing::Pr2(), WithPieces()));
  EXPECT_NO_THROW(World::Build(OneObject(broken.name), catalog, testing::Pr2()));  // no pieces
  std::string error = "no error";
  try {
    World::Build(OneObject(broken.name), catalog, testing::Pr2(), WithPieces());
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_THAT(error, HasSubstr("object class '" + broken.name + "'"));
  EXPECT_THAT(error, HasSubstr(piece.filename().string()));
  EXPECT_FALSE(catalog.Find(broken.name).piece_files->loaded());
  EXPECT_THROW(catalog.LoadAllPieces(), std::runtime_error);
  fs::remove_all(dir);
}

TEST(ObjectCatalogTest, ShapesGivenInCodeKeepTheirPieces) {
  CatalogObject model;
  model.class_name = "two_boxes";
  model.mesh = std::make_shared<const TriangleMesh>(MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.1)));
  model.convex_pieces = {model.mesh, model.mesh};
  ObjectCatalog catalog;
  catalog.Add(model);
  EXPECT_EQ(catalog.Find("two_boxes").ConvexPieces().size(), 2u);
  EXPECT_TRUE(testing::Shapes().Find("test_box").ConvexPieces().empty());  // hull of the mesh
}

}  // namespace
}  // namespace vantage::sim
