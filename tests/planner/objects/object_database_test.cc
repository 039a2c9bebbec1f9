// The object database loader on the committed assets, and every bad-input case it must report
// with the file and the field.

#include "planner/objects/object_database.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>

#include "tests/test_support.h"

namespace vantage::planner {
namespace {

namespace fs = std::filesystem;

fs::path Assets() { return testing::SourceDir() / "assets" / "objects"; }

const std::vector<std::string> kClasses = {"bowl", "cooking_pot", "cup",   "frying_pan",
                                           "mug",  "pitcher",     "plate", "saucepan"};

TEST(ObjectDatabaseTest, LoadsEveryCommittedClass) {
  const ObjectDatabase db = ObjectDatabase::Load(Assets());
  std::vector<std::string> names;
  for (const ObjectClass& c : db.classes()) names.push_back(c.name);
  EXPECT_EQ(names, kClasses);  // sorted by name
  for (const ObjectClass& c : db.classes()) {
    SCOPED_TRACE(c.name);
    EXPECT_GT(c.mass_kg, 0.0);
    EXPECT_TRUE((c.extent_m.array() > 0.0).all());
    EXPECT_TRUE(fs::is_regular_file(c.mesh_file));
    EXPECT_TRUE(c.mesh_file.is_absolute());
    EXPECT_GE(c.decomposition_files.size(), 2U);
    EXPECT_GE(c.cloud.p_O.size(), 1500U);
    EXPECT_LE(c.cloud.p_O.size(), 5000U);
    EXPECT_EQ(c.cloud.p_O.size(), c.cloud.n_O.size());
    EXPECT_EQ(c.cloud.p_O.size(), c.cloud.label.size());
    for (const int label : c.cloud.label) EXPECT_NO_THROW(c.Symmetry(label));
    double total = 0.0;
    for (const StablePose& p : c.stable_poses) {
      total += p.probability;
      EXPECT_NEAR(p.R_PO.determinant(), 1.0, 1e-9);
      EXPECT_GE(p.z_m, 0.0);
    }
    EXPECT_NEAR(total, 1.0, 1e-3);
    EXPECT_GE(c.grasps.size(), 8U);
    for (const Grasp& g : c.grasps) {
      EXPECT_GT(g.opening_m, 0.0);
      EXPECT_LE(g.opening_m, kMaxGripperOpening_m);
      EXPECT_NEAR(g.X_OG.linear().determinant(), 1.0, 1e-6);
    }
    // Every class rests upright: the identity orientation with O's origin on the plane.
    const bool upright = std::any_of(
        c.stable_poses.begin(), c.stable_poses.end(),
        [](const StablePose& p) { return p.R_PO.isIdentity(1e-9) && std::abs(p.z_m) < 1e-9; });
    EXPECT_TRUE(upright);
  }
  EXPECT_TRUE(db.Contains("mug"));
  EXPECT_FALSE(db.Contains("teapot"));
  try {
    db.Find("teapot");
    FAIL() << "Find should throw";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("known: bowl, cooking_pot"), std::string::npos);
  }
}

TEST(ObjectDatabaseTest, UsableGraspsPerStablePose) {
  const ObjectDatabase db = ObjectDatabase::Load(Assets());
  for (const ObjectClass& c : db.classes()) {
    SCOPED_TRACE(c.name);
    for (int i = 0; i < static_cast<int>(c.stable_poses.size()); ++i) {
      const std::vector<int>& usable = c.stable_poses[i].grasp_indices;
      EXPECT_TRUE(std::is_sorted(usable.begin(), usable.end()));
      const std::vector<const Grasp*> grasps = c.UsableGrasps(i);
      ASSERT_EQ(grasps.size(), usable.size());
      for (std::size_t k = 0; k < usable.size(); ++k) {
        EXPECT_EQ(grasps[k], &c.grasps[usable[k]]);
      }
      int count = 0;
      for (int g = 0; g < static_cast<int>(c.grasps.size()); ++g) {
        count += c.GraspUsableInPose(i, g) ? 1 : 0;
      }
      EXPECT_EQ(count, static_cast<int>(usable.size()));
    }
    EXPECT_THROW(c.GraspUsableInPose(static_cast<int>(c.stable_poses.size()), 0),
                 std::out_of_range);
    EXPECT_THROW(c.GraspUsableInPose(0, static_cast<int>(c.grasps.size())), std::out_of_range);
    EXPECT_THROW(c.UsableGrasps(-1), std::out_of_range);
  }
  // Upside down, a bowl's grasps that come from below its rim would cut the table.
  const ObjectClass& bowl = db.Find("bowl");
  ASSERT_EQ(bowl.stable_poses.size(), 2U);
  EXPECT_LT(bowl.stable_poses[1].grasp_indices.size(), bowl.grasps.size());
}

TEST(ObjectDatabaseTest, ConfusablePairsShareTheirBodies) {
  const ObjectDatabase db = ObjectDatabase::Load(Assets());
  // Mug and cup: the same body; bowl and pan: the same 24 cm rim; the handle tells them apart.
  EXPECT_DOUBLE_EQ(db.Find("mug").extent_m.y(), db.Find("cup").extent_m.y());
  EXPECT_DOUBLE_EQ(db.Find("mug").extent_m.z(), db.Find("cup").extent_m.z());
  EXPECT_DOUBLE_EQ(db.Find("bowl").extent_m.y(), db.Find("frying_pan").extent_m.y());
  for (const char* with_handle : {"mug", "frying_pan", "saucepan", "pitcher", "cooking_pot"}) {
    const ObjectClass& c = db.Find(with_handle);
    EXPECT_GT(std::count(c.cloud.label.begin(), c.cloud.label.end(), 1), 50) << with_handle;
  }
  for (const char* without : {"bowl", "cup", "plate"}) {
    const ObjectClass& c = db.Find(without);
    EXPECT_EQ(std::count(c.cloud.label.begin(), c.cloud.label.end(), 0),
              static_cast<long>(c.cloud.label.size()))
        << without;
  }
}

// Rotating a point labelled with a revolution (or n-fold) symmetry about its axis lands on the
// surface: within the template's sampling tolerance of another template point. Points labelled
// "none" mostly do not (or the labels would be meaningless).
TEST(ObjectDatabaseTest, LabelsAgreeWithSymmetry) {
  const ObjectDatabase db = ObjectDatabase::Load(Assets());
  for (const ObjectClass& c : db.classes()) {
    SCOPED_TRACE(c.name);
    const auto& p = c.cloud.p_O;
    // Sampling tolerance: the largest nearest-neighbour gap of the even sampling.
    double spacing = 0.0;
    std::vector<double> nn(p.size(), 1e9);
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (i != j) nn[i] = std::min(nn[i], (p[i] - p[j]).norm());
      }
      spacing = std::max(spacing, nn[i]);
    }
    const double tol = 1.2 * spacing;
    const auto distance_to_cloud = [&](const Eigen::Vector3d& q) {
      double best = 1e9;
      for (const auto& r : p) best = std::min(best, (r - q).norm());
      return best;
    };
    std::mt19937_64 rng(7);
    int symmetric = 0, symmetric_on = 0, asymmetric = 0, asymmetric_off = 0;
    for (std::size_t i = 0; i < p.size(); i += 7) {
      const SymmetryDef& s = c.Symmetry(c.cloud.label[i]);
      double angle = 0.0;
      if (s.type == SymmetryType::kRevolution) {
        angle = 0.3 + 5.5 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      } else if (s.type == SymmetryType::kNFold) {
        angle = 2.0 * std::numbers::pi / s.order;
      } else {
        angle = std::numbers::pi / 2.0;
      }
      const Eigen::Vector3d q = s.point_O + Eigen::AngleAxisd(angle, s.axis_O) * (p[i] - s.point_O);
      const bool on = distance_to_cloud(q) <= tol;
      if (s.type == SymmetryType::kNone) {
        ++asymmetric;
        asymmetric_off += on ? 0 : 1;
      } else {
        ++symmetric;
        symmetric_on += on ? 1 : 0;
      }
    }
    EXPECT_EQ(symmetric_on, symmetric) << "tolerance " << tol;
    if (asymmetric > 0) {
      EXPECT_GT(asymmetric_off, asymmetric / 2);
    }
  }
}

// --- bad input ------------------------------------------------------------------------------

class BadInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vantage_objdb_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(Assets() / "mug", dir_ / "mug", fs::copy_options::recursive);
    std::ifstream in(Yaml());
    std::stringstream ss;
    ss << in.rdbuf();
    yaml_ = ss.str();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Yaml() const { return dir_ / "mug" / "object.yaml"; }
  void WriteYaml(const std::string& text) const { std::ofstream(Yaml()) << text; }
  // Replaces the first match of `pattern` in the committed object.yaml.
  void Edit(const std::string& pattern, const std::string& replacement) const {
    const std::string edited = std::regex_replace(yaml_, std::regex(pattern), replacement,
                                                  std::regex_constants::format_first_only);
    ASSERT_NE(edited, yaml_) << pattern;
    WriteYaml(edited);
  }
  // Loading fails with a message naming the file and containing `field`.
  void ExpectError(const std::string& field) const {
    try {
      ObjectDatabase::Load(dir_);
      FAIL() << "expected an error about " << field;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("mug"), std::string::npos) << what;
      EXPECT_NE(what.find(field), std::string::npos) << what;
    }
  }
  fs::path dir_;
  std::string yaml_;
};

TEST_F(BadInputTest, CopyLoads) { EXPECT_EQ(ObjectDatabase::Load(dir_).classes().size(), 1U); }

TEST_F(BadInputTest, MissingMesh) {
  fs::remove(dir_ / "mug" / "mesh.obj");
  ExpectError("field 'mesh': file not found");
}

TEST_F(BadInputTest, MissingMeshField) {
  Edit("mesh: mesh.obj\n", "");
  ExpectError("field 'mesh': missing");
}

TEST_F(BadInputTest, MissingConvexPiece) {
  fs::remove(dir_ / "mug" / "convex" / "piece_03.obj");
  ExpectError("field 'decomposition[3]'");
}

TEST_F(BadInputTest, UnknownSymmetry) {
  Edit("type: revolution", "type: spiral");
  ExpectError("field 'symmetry[0].type': unknown symmetry type 'spiral'");
}

TEST_F(BadInputTest, NFoldWithoutOrder) {
  Edit("type: revolution", "type: n-fold");
  ExpectError("symmetry[0].order");
}

TEST_F(BadInputTest, GraspWiderThanGripper) {
  Edit("opening_m: [0-9.]+", "opening_m: 0.1200");
  ExpectError("field 'grasps[0].opening_m'");
}

TEST_F(BadInputTest, MalformedYaml) {
  WriteYaml("format_version: 1\nname: [mug\n  mass_kg: : :\n");
  ExpectError("malformed YAML");
}

TEST_F(BadInputTest, NotAMapping) {
  WriteYaml("- just\n- a list\n");
  ExpectError("must be a mapping");
}

TEST_F(BadInputTest, WrongFormatVersion) {
  Edit("format_version: 2", "format_version: 7");
  ExpectError("field 'format_version': unsupported version 7");
}

TEST_F(BadInputTest, VersionOneHasNoUsableGrasps) {
  Edit("format_version: 2", "format_version: 1");
  ExpectError("field 'format_version': unsupported version 1 (this build reads 2)");
}

TEST_F(BadInputTest, UsableGraspThatDoesNotExist) {
  Edit("usable_grasps: \\[g[0-9]+", "usable_grasps: [g99");
  ExpectError("field 'stable_poses[0].usable_grasps[0]': no grasp named 'g99'");
}

TEST_F(BadInputTest, UsableGraspsMissing) {
  Edit("    usable_grasps: [^\n]*\n", "");
  ExpectError("field 'stable_poses[0].usable_grasps': missing");
}

TEST_F(BadInputTest, UsableGraspsNotAList) {
  Edit("usable_grasps: \\[[^\\]]*\\]", "usable_grasps: g00");
  ExpectError("field 'stable_poses[0].usable_grasps': expected a list of grasp names");
}

TEST_F(BadInputTest, UsableGraspListedTwice) {
  Edit("usable_grasps: \\[(g[0-9]+)", "usable_grasps: [$1, $1");
  ExpectError("field 'stable_poses[0].usable_grasps': a grasp is listed twice");
}

TEST_F(BadInputTest, GraspNameUsedTwice) {
  Edit("name: g01", "name: g00");
  ExpectError("field 'grasps[1].name': grasp name 'g00' used twice");
}

TEST_F(BadInputTest, MissingMass) {
  Edit("mass_kg: [0-9.]+\n", "");
  ExpectError("field 'mass_kg': missing");
}

TEST_F(BadInputTest, NonNumericExtent) {
  Edit("extent_m: \\[[^\\]]*\\]", "extent_m: [0.1, wide, 0.1]");
  ExpectError("field 'extent_m[1]'");
}

TEST_F(BadInputTest, NameDiffersFromFolder) {
  Edit("name: mug", "name: cup");
  ExpectError("field 'name'");
}

TEST_F(BadInputTest, ProbabilitiesDoNotSumToOne) {
  Edit("probability: [0-9.]+", "probability: 0.9000");
  ExpectError("field 'stable_poses'");
}

TEST_F(BadInputTest, NonUnitQuaternion) {
  Edit("quaternion_PO_wxyz: \\[[^\\]]*\\]", "quaternion_PO_wxyz: [2, 0, 0, 0]");
  ExpectError("field 'stable_poses[0].quaternion_PO_wxyz'");
}

TEST_F(BadInputTest, UndefinedLabelInCloud) {
  // Drop the definition of label 1 (the handle): the cloud still carries it.
  Edit("  - label: 1\n    type: none\n", "");
  ExpectError("label 1");
}

TEST_F(BadInputTest, CorruptTemplateCloud) {
  std::ofstream(dir_ / "mug" / "template.pcd") << "this is not a point cloud\n";
  ExpectError("field 'template_cloud'");
}

TEST_F(BadInputTest, TemplateCloudWithoutLabels) {
  std::ofstream(dir_ / "mug" / "template.pcd")
      << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n0 0 0\n";
  ExpectError("field 'normal_x' missing");
}

// Before: a mesh or piece path leaving the class folder ("../") was followed, and unknown keys
// (a typo such as "mas_kg" beside a real key, or an entry's stray key) were ignored.
TEST_F(BadInputTest, MeshPathLeavingTheClassFolder) {
  fs::copy(dir_ / "mug" / "mesh.obj", dir_ / "outside.obj");
  Edit("mesh: mesh.obj", "mesh: ../outside.obj");
  ExpectError("field 'mesh': '../outside.obj' leaves the class folder");
  Edit("convex/piece_00.obj", "convex/../../outside.obj");
  ExpectError("field 'decomposition[0]': 'convex/../../outside.obj' leaves the class folder");
}

TEST_F(BadInputTest, PathsInsideTheClassFolderStillLoad) {
  Edit("mesh: mesh.obj", "mesh: convex/../mesh.obj");
  EXPECT_EQ(ObjectDatabase::Load(dir_).classes().size(), 1U);
}

TEST_F(BadInputTest, UnknownKeys) {
  Edit("mass_kg:", "mas_kg: 1\nmass_kg:");
  ExpectError("field 'mas_kg': unknown key (known: format_version, name,");
  Edit("    opening_m:", "    openin_m: 0.05\n    opening_m:");
  ExpectError("field 'grasps[0].openin_m': unknown key");
  Edit("    z_m:", "    zm: 0\n    z_m:");
  ExpectError("field 'stable_poses[0].zm': unknown key");
  Edit("    type: revolution", "    type: revolution\n    ordr: 2");
  ExpectError("field 'symmetry[0].ordr': unknown key");
}

TEST(ObjectDatabaseTest, EmptyOrMissingDirectory) {
  EXPECT_THROW(ObjectDatabase::Load("/nonexistent/vantage/objects"), std::runtime_error);
  const fs::path empty = fs::temp_directory_path() / "vantage_objdb_empty";
  fs::create_directories(empty);
  EXPECT_THROW(ObjectDatabase::Load(empty), std::runtime_error);
  fs::remove_all(empty);
}

TEST(TemplateCloudTest, WriteThenReadIsExactForFloats) {
  TemplateCloud cloud;
  cloud.p_O = {{0.25, -0.5, 1.0}, {0.125, 0.0, -2.0}};
  cloud.n_O = {{0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}};
  cloud.label = {0, 1};
  const fs::path file = fs::temp_directory_path() / "vantage_template_roundtrip.pcd";
  WriteTemplateCloud(cloud, file);
  const TemplateCloud back = ReadTemplateCloud(file);
  EXPECT_EQ(back.p_O, cloud.p_O);
  EXPECT_EQ(back.n_O, cloud.n_O);
  EXPECT_EQ(back.label, cloud.label);
  fs::remove(file);
  cloud.label.pop_back();
  EXPECT_THROW(WriteTemplateCloud(cloud, file), std::runtime_error);
}

TEST(ObjectDatabaseTest, DefaultDirIsTheCheckoutsAssets) {
  if (std::getenv("VANTAGE_OBJECT_DB") != nullptr) GTEST_SKIP() << "VANTAGE_OBJECT_DB is set";
  EXPECT_EQ(fs::weakly_canonical(DefaultObjectDatabaseDir()), fs::weakly_canonical(Assets()));
}

}  // namespace
}  // namespace vantage::planner
