// The mesh importer: symmetry detection on real YCB scans (skipped without ../shared), the
// frame it puts meshes in, and every bad input it must reject with the file named.

#include "sim/objects/importer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "planner/objects/object_database.h"
#include "sim/objects/class_catalog.h"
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
  for (const ClassSpec& spec : LoadClassCatalog(DefaultClassCatalogFile())) {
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

// Before: a NaN vertex crashed the import (signal); two cubes sharing only a corner passed every
// edge test and were imported.
TEST_F(ImporterBadInputTest, NanVertex) {
  TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  WriteObj(box, (dir_ / "nan.obj").string(), "box");
  std::string text;
  {
    std::ifstream in(dir_ / "nan.obj");
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const std::size_t v = text.find("\nv ");
  ASSERT_NE(v, std::string::npos);
  text.insert(v + 3, "nan ");
  const std::size_t end = text.find('\n', v + 1);
  text.erase(text.rfind(' ', end), end - text.rfind(' ', end));  // keep three coordinates
  std::ofstream(dir_ / "nan.obj") << text;
  ExpectError(dir_ / "nan.obj", "is not finite");
}

TEST_F(ImporterBadInputTest, TwoCubesSharingACorner) {
  TriangleMesh a = MakeBoxMesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  TriangleMesh b = a;
  // Move b so that its corner (-0.05, -0.05, -0.05) lands on a's corner (0.05, 0.05, 0.05), and
  // share that vertex.
  for (auto& p : b.vertices_M) p += Eigen::Vector3d(0.1, 0.1, 0.1);
  TriangleMesh both = a;
  AppendMesh(b, both);
  both = WeldVertices(both, 0.0);
  WriteObj(both, (dir_ / "touching.obj").string(), "two cubes");
  ExpectError(dir_ / "touching.obj", "form more than one fan");
}

TEST_F(ImporterBadInputTest, TooManyTriangles) {
  // A closed cylinder of 80 000 sides: 320 000 triangles, beyond kMaxImportTriangles.
  const int n = 80000;
  std::ofstream out(dir_ / "cylinder.obj");
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    out << "v " << 0.05 * std::cos(a) << " " << 0.05 * std::sin(a) << " 0\n";
    out << "v " << 0.05 * std::cos(a) << " " << 0.05 * std::sin(a) << " 0.1\n";
  }
  out << "v 0 0 0\nv 0 0 0.1\n";
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const int b0 = 2 * i + 1, t0 = 2 * i + 2, b1 = 2 * j + 1, t1 = 2 * j + 2;
    out << "f " << b0 << " " << b1 << " " << t1 << "\nf " << b0 << " " << t1 << " " << t0 << "\n";
    out << "f " << 2 * n + 1 << " " << b1 << " " << b0 << "\nf " << 2 * n + 2 << " " << t0 << " "
        << t1 << "\n";
  }
  out.close();
  ExpectError(dir_ / "cylinder.obj", "320000 triangles, more than the 300000");
}

TEST_F(ImporterBadInputTest, SizeOutsideTheTabletopRange) {
  // A 1.6 m pan-sized box (the skillet STL ran 570 s): refused at once, naming --scale.
  WriteObj(MakeBoxMesh(Eigen::Vector3d(1.6, 0.3, 0.05)), (dir_ / "big.obj").string(), "big");
  ExpectError(dir_ / "big.obj", "outside the tabletop range [0.01, 1] m");
  WriteObj(MakeBoxMesh(Eigen::Vector3d(0.005, 0.005, 0.005)), (dir_ / "tiny.obj").string(), "t");
  ExpectError(dir_ / "tiny.obj", "outside the tabletop range");
}

TEST_F(ImporterBadInputTest, OptionsOutOfRange) {
  WriteObj(MakeBoxMesh(Eigen::Vector3d(0.05, 0.05, 0.05)), (dir_ / "box.obj").string(), "box");
  const auto error_of = [&](const ImportOptions& o) {
    try {
      ImportMesh(dir_ / "box.obj", o);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ImportOptions o = Named("box");
  o.scale = std::nan("");
  EXPECT_NE(error_of(o).find("--scale: nan is not a finite number in (0, 1000]"),
            std::string::npos);
  o = Named("box");
  o.mass_kg = -1.0;
  EXPECT_NE(error_of(o).find("--mass: -1 kg"), std::string::npos);
  o = Named("box");
  o.density_kg_m3 = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(o).find("--density: inf"), std::string::npos);
  o = Named("box");
  o.wall_m = 0.0;
  EXPECT_NE(error_of(o).find("--wall: 0 m"), std::string::npos);
  EXPECT_THROW(ParseUpAxis("w"), std::runtime_error);
  EXPECT_THROW(ParseMassFill("hollow"), std::runtime_error);
}

// --scale, --up and the mass fill: a box given in mm with y up becomes the same box in m with
// z up; a shell's mass is area × wall × density, a solid's volume × density.
TEST(ImporterTest, ScaleUpAxisAndMassFill) {
  const fs::path dir = fs::temp_directory_path() / "vantage_import_scale";
  fs::create_directories(dir);
  WriteObj(MakeBoxMesh(Eigen::Vector3d(60.0, 100.0, 40.0)), (dir / "mm.obj").string(), "box");
  ImportOptions o = Named("box_mm");
  o.scale = 0.001;
  o.R_up = ParseUpAxis("+y");
  o.symmetry = ParseSymmetryChoice("none");
  std::ostringstream progress;
  o.progress = &progress;
  const DatabaseEntry solid = ImportMesh(dir / "mm.obj", o);
  // The mesh's y (0.1 m) is now up; x stays 0.06 m, the old z 0.04 m.
  EXPECT_NEAR(solid.extent_m.z(), 0.100, 1e-6);
  EXPECT_NEAR(std::max(solid.extent_m.x(), solid.extent_m.y()), 0.060, 1e-6);
  EXPECT_NEAR(std::min(solid.extent_m.x(), solid.extent_m.y()), 0.040, 1e-6);
  EXPECT_NEAR(solid.model.mass_kg, 0.06 * 0.1 * 0.04 * 2400.0, 1e-9);
  EXPECT_NE(progress.str().find("import: read 12 triangles"), std::string::npos);
  EXPECT_NE(progress.str().find("import: stable poses, template cloud and grasps"),
            std::string::npos);
  o.fill = MassFill::kShell;
  o.wall_m = 0.002;
  o.density_kg_m3 = 1000.0;
  const DatabaseEntry shell = ImportMesh(dir / "mm.obj", o);
  const double area = 2.0 * (0.06 * 0.1 + 0.06 * 0.04 + 0.1 * 0.04);
  EXPECT_NEAR(shell.model.mass_kg, area * 0.002 * 1000.0, 1e-9);
  fs::remove_all(dir);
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
