// The mesh importer: symmetry detection on real YCB scans (skipped without ../shared), the
// frame it puts meshes in, and every bad input it must reject with the file named.

#include "sim/objects/importer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "planner/objects/object_database.h"
#include "sim/objects/generator.h"
#include "sim/objects/mesh_tools.h"
#include "tests/test_support.h"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;

int CountLabel(const DatabaseEntry& e, int label) {
  return static_cast<int>(std::count(e.cloud.label.begin(), e.cloud.label.end(), label));
}

const planner::SymmetryDef& Def(const DatabaseEntry& e, int label) {
  for (const auto& s : e.model.symmetries) {
    if (s.label == label) return s;
  }
  throw std::out_of_range("no label");
}

ImportOptions Named(const std::string& name) {
  ImportOptions o;
  o.name = name;
  return o;
}

// A generated model written as one OBJ (so the importer sees a plain mesh).
fs::path WriteGenerated(const std::string& name, const fs::path& dir) {
  for (const ClassSpec& spec : KitchenCatalog()) {
    if (spec.name != name) continue;
    const ObjectModel m = GenerateModel(spec);
    TriangleMesh all;
    for (const auto& p : m.parts) AppendMesh(p.mesh, all);
    fs::create_directories(dir);
    const fs::path file = dir / (name + ".obj");
    WriteObj(all, file.string(), name);
    return file;
  }
  throw std::runtime_error("no class " + name);
}

TEST(ImporterTest, GeneratedCupIsARevolutionAboutZ) {
  const fs::path dir = fs::temp_directory_path() / "vantage_import_cup";
  const DatabaseEntry e = ImportMesh(WriteGenerated("cup", dir), Named("cup_copy"));
  const planner::SymmetryDef& s = Def(e, 0);
  EXPECT_EQ(s.type, planner::SymmetryType::kRevolution);
  EXPECT_GT(std::abs(s.axis_O.z()), 0.999);
  EXPECT_LT(s.point_O.head<2>().norm(), 0.001);
  EXPECT_EQ(CountLabel(e, 0), static_cast<int>(e.cloud.label.size()));
  EXPECT_FALSE(e.stable_poses.empty());
  EXPECT_FALSE(e.grasps.empty());
  fs::remove_all(dir);
}

// `auto` on shapes that are n-fold but not bodies of revolution.
TriangleMesh PrismMesh(int sides, double radius_m, double height_m) {
  TriangleMesh m;
  for (const double z : {0.0, height_m}) {
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / sides;
      m.vertices_M.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a), z);
    }
  }
  const auto n = static_cast<std::uint32_t>(sides);
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});          // bottom, facing −z
    m.triangles.push_back({n, n + k, n + k + 1});  // top, facing +z
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t j = (k + 1) % n;
    m.triangles.push_back({k, j, n + j});
    m.triangles.push_back({k, n + j, n + k});
  }
  return m;
}

DatabaseEntry ImportShape(const TriangleMesh& mesh, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vantage_import_" + name);
  fs::create_directories(dir);
  WriteObj(mesh, (dir / "shape.obj").string(), name);
  DatabaseEntry e = ImportMesh(dir / "shape.obj", Named(name));
  fs::remove_all(dir);
  return e;
}

TEST(ImporterTest, SquareBoxIsFourFoldAboutZ) {
  const DatabaseEntry e = ImportShape(MakeBoxMesh(Eigen::Vector3d(0.10, 0.10, 0.06)), "sq_box");
  const planner::SymmetryDef& s = Def(e, 0);
  ASSERT_EQ(s.type, planner::SymmetryType::kNFold);
  EXPECT_EQ(s.order, 4);
  EXPECT_GT(std::abs(s.axis_O.z()), 0.999);
  EXPECT_LT(s.point_O.head<2>().norm(), 0.001);
  // Every point lies on a 4-fold symmetric surface.
  EXPECT_GT(CountLabel(e, 0), 0.97 * e.cloud.label.size());
  // Bottom, top and one side (the four sides are one pose under the 4-fold symmetry).
  EXPECT_EQ(e.stable_poses.size(), 3U);
  EXPECT_FALSE(e.grasps.empty());
}

TEST(ImporterTest, OblongBoxIsTwoFoldAboutZ) {
  const DatabaseEntry e = ImportShape(MakeBoxMesh(Eigen::Vector3d(0.08, 0.14, 0.05)), "ob_box");
  const planner::SymmetryDef& s = Def(e, 0);
  ASSERT_EQ(s.type, planner::SymmetryType::kNFold);
  EXPECT_EQ(s.order, 2);
  EXPECT_GT(std::abs(s.axis_O.z()), 0.999);
  EXPECT_GT(CountLabel(e, 0), 0.97 * e.cloud.label.size());
  // Bottom, top, a long side and a short side (opposite sides are one pose under 2-fold).
  EXPECT_EQ(e.stable_poses.size(), 4U);
}

TEST(ImporterTest, TriangularPrismIsThreeFoldNotARevolution) {
  // Invariant under 120° turns, so the revolution test must not turn by multiples of 120°.
  const DatabaseEntry e = ImportShape(PrismMesh(3, 0.06, 0.04), "tri_prism");
  const planner::SymmetryDef& s = Def(e, 0);
  ASSERT_EQ(s.type, planner::SymmetryType::kNFold);
  EXPECT_EQ(s.order, 3);
  EXPECT_GT(std::abs(s.axis_O.z()), 0.999);
}

TEST(ImporterTest, GeneratedPotHasARevolutionBodyAndTwoFoldHandles) {
  const fs::path dir = fs::temp_directory_path() / "vantage_import_pot";
  const DatabaseEntry e = ImportMesh(WriteGenerated("cooking_pot", dir), Named("pot_copy"));
  EXPECT_EQ(Def(e, 0).type, planner::SymmetryType::kRevolution);
  EXPECT_EQ(Def(e, 1).type, planner::SymmetryType::kNFold);
  EXPECT_EQ(Def(e, 1).order, 2);
  EXPECT_GT(CountLabel(e, 1), 30);
  fs::remove_all(dir);
}

TEST(ImporterTest, ForcedSymmetryChoices) {
  const fs::path dir = fs::temp_directory_path() / "vantage_import_forced";
  const fs::path mug = WriteGenerated("mug", dir);
  ImportOptions none = Named("mug_none");
  none.symmetry = ParseSymmetryChoice("none");
  const DatabaseEntry a = ImportMesh(mug, none);
  ASSERT_EQ(a.model.symmetries.size(), 1U);
  EXPECT_EQ(a.model.symmetries[0].type, planner::SymmetryType::kNone);
  ImportOptions nfold = Named("mug_nfold");
  nfold.symmetry = ParseSymmetryChoice("n-fold:4");
  const DatabaseEntry b = ImportMesh(mug, nfold);
  EXPECT_EQ(Def(b, 0).type, planner::SymmetryType::kNFold);
  EXPECT_EQ(Def(b, 0).order, 4);
  fs::remove_all(dir);
}

TEST(ImporterTest, ParsesSymmetryChoices) {
  EXPECT_EQ(ParseSymmetryChoice("auto").kind, SymmetryChoice::Kind::kAuto);
  EXPECT_EQ(ParseSymmetryChoice("revolution-z").kind, SymmetryChoice::Kind::kRevolutionZ);
  EXPECT_EQ(ParseSymmetryChoice("n-fold:6").order, 6);
  for (const char* bad : {"spiral", "n-fold:1", "n-fold:", "n-fold:x", "revolution"}) {
    try {
      ParseSymmetryChoice(bad);
      FAIL() << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("--symmetry: unknown symmetry"), std::string::npos);
    }
  }
}

class ImporterBadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vantage_import_bad_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void ExpectError(const fs::path& file, const std::string& part) {
    try {
      ImportMesh(file, Named("x"));
      FAIL() << "expected: " << part;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

TEST_F(ImporterBadInputTest, MissingMesh) { ExpectError(dir_ / "none.obj", "not found"); }

TEST_F(ImporterBadInputTest, UnreadableMesh) {
  std::ofstream(dir_ / "garbage.ply") << "ply\nthis is not a mesh at all\n";
  ExpectError(dir_ / "garbage.ply", "cannot read mesh");
}

TEST_F(ImporterBadInputTest, EmptyMesh) {
  std::ofstream(dir_ / "points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  ExpectError(dir_ / "points.obj", "");
}

TEST_F(ImporterBadInputTest, OpenMeshIsNotManifold) {
  // A box without its top.
  TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& t : box.triangles) {
    bool top = true;
    for (const auto i : t) top = top && box.vertices_M[i].z() > 0.0;
    if (!top) kept.push_back(t);
  }
  box.triangles = kept;
  WriteObj(box, (dir_ / "open.obj").string(), "open box");
  ExpectError(dir_ / "open.obj", "not a closed manifold");
}

TEST_F(ImporterBadInputTest, EdgeSharedByThreeTriangles) {
  TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  box.vertices_M.emplace_back(0.0, 0.3, 0.0);
  const auto t = box.triangles.front();
  box.triangles.push_back({t[0], t[1], static_cast<std::uint32_t>(box.vertices_M.size() - 1)});
  WriteObj(box, (dir_ / "fin.obj").string(), "box with a fin");
  ExpectError(dir_ / "fin.obj", "not a closed manifold");
}

TEST_F(ImporterBadInputTest, BadName) {
  WriteObj(MakeBoxMesh(Eigen::Vector3d(0.05, 0.05, 0.05)), (dir_ / "box.obj").string(), "box");
  ImportOptions o = Named("Bad Name!");
  try {
    ImportMesh(dir_ / "box.obj", o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--name"), std::string::npos);
  }
}

// --- real scans -----------------------------------------------------------------------------

DatabaseEntry ImportYcb(const fs::path& shared, const std::string& name) {
  return ImportMesh(shared / "data" / "ycb" / name / "textured.obj", Named("ycb_" + name));
}

TEST(ImporterYcbTest, BowlIsRevolutionSymmetric) {
  VANTAGE_REQUIRE_SHARED(shared);
  const DatabaseEntry e = ImportYcb(shared, "bowl");
  EXPECT_EQ(Def(e, 0).type, planner::SymmetryType::kRevolution);
  EXPECT_GT(std::abs(Def(e, 0).axis_O.z()), 0.99);
  EXPECT_GT(CountLabel(e, 0), 0.95 * e.cloud.label.size());
  EXPECT_FALSE(e.stable_poses.empty());
  EXPECT_FALSE(e.grasps.empty());
  EXPECT_NEAR(e.extent_m.z(), 0.055, 0.003);
}

TEST(ImporterYcbTest, PlateIsRevolutionSymmetric) {
  VANTAGE_REQUIRE_SHARED(shared);
  const DatabaseEntry e = ImportYcb(shared, "plate");
  EXPECT_EQ(Def(e, 0).type, planner::SymmetryType::kRevolution);
  EXPECT_GT(std::abs(Def(e, 0).axis_O.z()), 0.99);
  EXPECT_GT(CountLabel(e, 0), 0.95 * e.cloud.label.size());
  // The axis goes through the rim's centre (the middle of the round plate's bounding box), and
  // O's origin lies on it; the scan's resting face is only part of the foot ring, 17 mm off.
  const auto box = BoundingBox(e.mesh);
  EXPECT_LT((0.5 * (box[0] + box[1]) - Def(e, 0).point_O).head<2>().norm(), 0.0015);
  EXPECT_LT(Def(e, 0).point_O.head<2>().norm(), 1e-9);
  EXPECT_FALSE(e.stable_poses.empty());
}

TEST(ImporterYcbTest, MugBodyIsSymmetricAndItsHandleIsNot) {
  VANTAGE_REQUIRE_SHARED(shared);
  const DatabaseEntry e = ImportYcb(shared, "mug");
  const planner::SymmetryDef& s = Def(e, 0);
  ASSERT_EQ(s.type, planner::SymmetryType::kRevolution);
  EXPECT_GT(std::abs(s.axis_O.z()), 0.99);
  EXPECT_EQ(Def(e, 1).type, planner::SymmetryType::kNone);
  // Split the template points by their distance from the axis: the body's outer wall is the
  // radius below which 80% of the points lie (41 mm on this scan); the handle stands out more
  // than 6 mm beyond it; the 3 mm in between (rim bulge, handle roots) are not counted.
  std::vector<double> radial;
  for (const auto& p : e.cloud.p_O) {
    const Eigen::Vector3d d = p - s.point_O;
    radial.push_back((d - d.dot(s.axis_O) * s.axis_O).norm());
  }
  std::vector<double> sorted = radial;
  std::sort(sorted.begin(), sorted.end());
  const double wall = sorted[sorted.size() * 80 / 100];
  int handle = 0, handle_asym = 0, body = 0, body_sym = 0;
  for (std::size_t i = 0; i < radial.size(); ++i) {
    if (radial[i] > wall + 0.006) {
      ++handle;
      handle_asym += e.cloud.label[i] == 1 ? 1 : 0;
    } else if (radial[i] <= wall + 0.003) {
      ++body;
      body_sym += e.cloud.label[i] == 0 ? 1 : 0;
    }
  }
  // Measured: body 1514 of 1514 points labelled revolution, handle 88 of 89 labelled none
  // (1664 template points; the rest lie between the two bands).
  ASSERT_GT(handle, 50);
  EXPECT_GE(handle_asym, 0.95 * handle) << "handle points labelled asymmetric";
  ASSERT_GT(body, 1000);
  EXPECT_GE(body_sym, 0.98 * body) << "body points labelled symmetric";
  EXPECT_FALSE(e.stable_poses.empty());
  EXPECT_FALSE(e.grasps.empty());
}

}  // namespace
}  // namespace vantage::sim
