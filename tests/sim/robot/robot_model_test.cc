#include "sim/robot/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <set>

#include "tests/test_support.h"

namespace vantage::sim {
namespace {

using ::testing::HasSubstr;

// A three-link chain: base -(revolute z at (1,0,0))- arm -(prismatic x at (0.5,0,0))- slider
// -(fixed at (0,0,0.25), rpy (π/2,0,0))- tip. Exact FK answers follow by hand.
constexpr const char* kChain = R"(<?xml version="1.0"?>
<robot name="chain">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <visual><geometry><box size="0.2 0.4 0.6"/></geometry><material name="red"/></visual>
    <collision><origin xyz="0 0 0.3"/><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
  </link>
  <link name="arm">
    <collision><geometry><cylinder radius="0.05" length="1.0"/></geometry></collision>
  </link>
  <link name="slider"><visual><geometry><sphere radius="0.1"/></geometry>
    <material name="inline"><color rgba="0 0.5 1 0.5"/></material></visual></link>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3" effort="10"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="arm"/><child link="slider"/>
    <origin xyz="0.5 0 0"/><axis xyz="2 0 0"/>
    <limit lower="0" upper="0.3" velocity="0.1" effort="100"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="slider"/><child link="tip"/>
    <origin xyz="0 0 0.25" rpy="1.5707963267948966 0 0"/>
  </joint>
</robot>
)";

RobotModel LoadChain() { return RobotModel::FromString(kChain, ".", PackagePaths(), "chain.urdf"); }

TEST(RobotModelTest, ParsesLinksJointsLimitsAndMaterials) {
  const RobotModel model = LoadChain();
  EXPECT_EQ(model.name(), "chain");
  ASSERT_EQ(model.links().size(), 4U);
  ASSERT_EQ(model.joints().size(), 3U);
  EXPECT_EQ(model.links()[0].name, "base");
  EXPECT_EQ(model.links()[3].name, "tip");
  const RobotJoint& shoulder =
      model.joints()[static_cast<std::size_t>(model.JointIndex("shoulder"))];
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -2.0);
  EXPECT_DOUBLE_EQ(shoulder.upper, 2.0);
  EXPECT_DOUBLE_EQ(shoulder.velocity, 3.0);
  EXPECT_DOUBLE_EQ(shoulder.effort, 10.0);
  const RobotJoint& extend = model.joints()[static_cast<std::size_t>(model.JointIndex("extend"))];
  EXPECT_EQ(extend.type, JointType::kPrismatic);
  EXPECT_TRUE(extend.axis_J.isApprox(Eigen::Vector3d::UnitX()));  // normalised from (2, 0, 0)

  const RobotLink& base = model.links()[0];
  ASSERT_EQ(base.visuals.size(), 1U);
  ASSERT_EQ(base.collisions.size(), 1U);
  EXPECT_EQ(base.visuals[0].type, ShapeType::kBox);
  EXPECT_EQ(base.visuals[0].material, "red");
  EXPECT_FLOAT_EQ(base.visuals[0].rgba[0], 1.0F);
  EXPECT_FLOAT_EQ(base.visuals[0].rgba[1], 0.0F);
  EXPECT_DOUBLE_EQ(base.collisions[0].X_LS.translation().z(), 0.3);
  const auto [lo, hi] = BoundingBox(*base.visuals[0].mesh);
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(-0.1, -0.2, -0.3)));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  const RobotLink& slider = model.links()[2];
  ASSERT_EQ(slider.visuals.size(), 1U);
  EXPECT_EQ(slider.visuals[0].type, ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(slider.visuals[0].radius_m, 0.1);
  EXPECT_FLOAT_EQ(slider.visuals[0].rgba[2], 1.0F);
  EXPECT_FLOAT_EQ(slider.visuals[0].rgba[3], 0.5F);
  EXPECT_EQ(model.links()[1].collisions[0].type, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(model.links()[1].collisions[0].length_m, 1.0);
}

TEST(RobotModelTest, ForwardKinematicsGivesExactPoses) {
  const RobotModel model = LoadChain();
  JointValues q = model.ZeroConfiguration();
  q[static_cast<std::size_t>(model.JointIndex("shoulder"))] = std::numbers::pi / 2;
  q[static_cast<std::size_t>(model.JointIndex("extend"))] = 0.25;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = Eigen::Vector3d(0, 0, 2);
  const std::vector<Eigen::Isometry3d> X_WL = model.LinkPoses(q, X_WR);
  // arm: at (1, 0, 2), rotated 90° about z; the slider moves 0.5 + 0.25 along arm x = W y.
  EXPECT_TRUE(X_WL[1].translation().isApprox(Eigen::Vector3d(1, 0, 2), 1e-15));
  EXPECT_NEAR((X_WL[2].translation() - Eigen::Vector3d(1, 0.75, 2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((X_WL[3].translation() - Eigen::Vector3d(1, 0.75, 2.25)).norm(), 0.0, 1e-15);
  // tip: Rz(90°)·Rx(90°) maps tip z to W -x... check its axes exactly.
  const Eigen::Matrix3d R = X_WL[3].linear();
  EXPECT_NEAR((R.col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((R.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  // RelativePose agrees with LinkPoses.
  const Eigen::Isometry3d X_RT = model.RelativePose(0, 3, q);
  EXPECT_TRUE((X_WR * X_RT).isApprox(X_WL[3], 1e-15));
}

TEST(RobotModelTest, RejectsJointValuesOutsideLimits) {
  const RobotModel model = LoadChain();
  JointValues q = model.ZeroConfiguration();
  q[static_cast<std::size_t>(model.JointIndex("extend"))] = 0.31;
  try {
    model.LinkPoses(q);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'extend' value 0.31"));
    EXPECT_THAT(e.what(), HasSubstr("[0, 0.3]"));
  }
  EXPECT_THROW(model.LinkPoses(JointValues(2, 0.0)), std::invalid_argument);
}

TEST(RobotModelTest, IgnoresUnusedTags) {
  const std::string xml = R"(<robot name="r">
  <link name="a"/><link name="b" type="laser"/><link name="c"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
    <calibration rising="0.1"/><safety_controller k_velocity="10" soft_lower_limit="-1" soft_upper_limit="1"/>
    <dynamics damping="1"/><limit effort="1" velocity="2"/></joint>
  <joint name="m" type="revolute"><parent link="b"/><child link="c"/>
    <mimic joint="j" multiplier="2"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <transmission name="t" type="pr2_mechanism_model/SimpleTransmission"><actuator name="x"/><joint name="j"/></transmission>
  <gazebo reference="b"><sensor type="ray" name="s"><ray><scan/></ray></sensor></gazebo>
</robot>)";
  const RobotModel model = RobotModel::FromString(xml, ".", PackagePaths());
  EXPECT_EQ(model.links().size(), 3U);
  EXPECT_EQ(model.joints()[0].type, JointType::kContinuous);
  EXPECT_DOUBLE_EQ(model.joints()[0].velocity, 2.0);
  // The mimic tag is ignored: joint m moves only by its own value.
  JointValues q = model.ZeroConfiguration();
  q[0] = 1.0;
  EXPECT_TRUE(model.LinkPoses(q)[2].linear().isApprox(
      Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix()));
}

std::string ErrorOf(const std::string& xml, const PackagePaths& packages = PackagePaths(),
                    const std::filesystem::path& base = ".") {
  try {
    RobotModel::FromString(xml, base, packages, "bad.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotModelTest, MalformedXmlNamesTheLine) {
  const std::string message =
      ErrorOf("<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n");
  EXPECT_THAT(message, HasSubstr("bad.urdf:"));
  EXPECT_THAT(message, HasSubstr("malformed XML"));
  // TinyXML reports the unclosed element's line (2).
  EXPECT_THAT(message, ::testing::ContainsRegex("bad\\.urdf:[23]:"));
  EXPECT_THAT(ErrorOf("<robot name=\"r\"><link name=\"a\"/>"), HasSubstr("malformed XML"));
  EXPECT_THAT(ErrorOf("<model/>"), HasSubstr("root element is not <robot>"));
}

// Before: a '%' in an attribute value reached printf inside urdfdom's logging as a format
// directive; `%1$` made glibc abort the process (found by fuzz.urdf).
TEST(RobotModelTest, APercentInAnAttributeIsAnErrorNotAFormat) {
  const std::string message = ErrorOf(
      "<robot name=\"r\">\n  <link name=\"a\">\n    <collision><geometry><box "
      "size=\"%1$0.4 0.6\"/></geometry></collision>\n  </link>\n</robot>\n");
  EXPECT_THAT(message, HasSubstr("bad.urdf:3: attribute 'size' of <box> contains '%'"));
  EXPECT_THAT(ErrorOf("<robot name=\"%s%n\"><link name=\"a\"/></robot>"),
              HasSubstr("attribute 'name' of <robot> contains '%'"));
}

TEST(RobotModelTest, JointNamingAMissingLinkIsAnError) {
  const std::string message = ErrorOf(R"(<robot name="r">
  <link name="a"/>
  <joint name="j" type="fixed">
    <parent link="a"/>
    <child link="ghost"/>
  </joint>
</robot>)");
  EXPECT_THAT(message,
              HasSubstr("bad.urdf:5: joint 'j' names child link 'ghost', which no <link> defines"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><child link="b"/></joint></robot>)"),
              HasSubstr("joint 'j' has no <parent link=...>"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="a"/></robot>)"),
              HasSubstr("link 'a' is defined twice"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="floating"><parent link="a"/><child link="b"/></joint></robot>)"),
              HasSubstr("joint 'j' has an unsupported type"));
  // urdfdom's own checks surface with its message (a revolute joint needs <limit>).
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>)"),
              HasSubstr("urdfdom rejected the model"));
}

// Before: a URDF whose joints form a cycle crashed inside urdfdom (a signal).
TEST(RobotModelTest, JointCyclesAndSecondParentsAreErrors) {
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)"),
              HasSubstr("closes a cycle of joints through link"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>)"),
              HasSubstr("bad.urdf:4: joint 'cb' gives link 'b' a second parent (joint 'ab' at "
                        "line 2 is its first)"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>)"),
              HasSubstr("closes a cycle of joints through link"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/>
  <joint name="aa" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)"),
              HasSubstr("joint 'aa' joins link 'a' to itself"));
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="j" type="fixed"><parent link="a"/><child link="c"/></joint></robot>)"),
              HasSubstr("joint 'j' is defined twice"));
}

TEST(RobotModelTest, NonFiniteJointOriginsAreErrors) {
  EXPECT_THAT(ErrorOf(R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><origin xyz="nan 0 0"/><parent link="a"/><child link="b"/>
  </joint></robot>)"),
              ::testing::AnyOf(HasSubstr("joint 'j': its origin or axis is not finite"),
                               HasSubstr("urdfdom rejected the model")));
}

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("vantage_robot_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void WriteTetrahedronObj(const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

std::string MeshUrdf(const std::string& uri) {
  return R"(<robot name="r"><link name="a"><visual><geometry><mesh filename=")" + uri +
         R"(" scale="2 3 4"/></geometry></visual><collision><geometry><mesh filename=")" + uri +
         R"("/></geometry></collision></link></robot>)";
}

TEST(RobotModelTest, ResolvesPackageUrisAndAppliesMeshScale) {
  TempDir dir;
  WriteTetrahedronObj(dir.path() / "pkg" / "meshes" / "tet.obj");
  PackagePaths packages;
  packages.Add("other", dir.path() / "nowhere");
  packages.AddSpec("my_pkg=" + (dir.path() / "pkg").string());
  const RobotModel model =
      RobotModel::FromString(MeshUrdf("package://my_pkg/meshes/tet.obj"), ".", packages);
  const LinkShape& visual = model.links()[0].visuals[0];
  EXPECT_EQ(visual.type, ShapeType::kMesh);
  EXPECT_EQ(visual.mesh_path, dir.path() / "pkg" / "meshes" / "tet.obj");
  const auto [lo, hi] = BoundingBox(*visual.mesh);
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(2, 3, 4)));
  EXPECT_TRUE(lo.isZero());
  EXPECT_EQ(visual.mesh->triangles.size(), 4U);
  const auto [clo, chi] = BoundingBox(*model.links()[0].collisions[0].mesh);
  EXPECT_TRUE(chi.isApprox(Eigen::Vector3d(1, 1, 1)));
  // Relative paths resolve against the URDF's folder, file:// URIs to their path.
  EXPECT_NO_THROW(RobotModel::FromString(MeshUrdf("pkg/meshes/tet.obj"), dir.path(), packages));
  EXPECT_NO_THROW(RobotModel::FromString(
      MeshUrdf("file://" + (dir.path() / "pkg/meshes/tet.obj").string()), ".", packages));
}

TEST(RobotModelTest, PackagePathsFromTheEnvironmentList) {
  PackagePaths packages;
  packages.AddList("a=/x:b=/y::c=/z");
  ASSERT_EQ(packages.entries().size(), 3U);
  EXPECT_EQ(packages.entries()[1].first, "b");
  EXPECT_EQ(packages.entries()[2].second, "/z");
  EXPECT_EQ(packages.Resolve("package://b/m/x.stl", "."), std::filesystem::path("/y/m/x.stl"));
  EXPECT_THROW(packages.AddSpec("nodir"), std::invalid_argument);
  EXPECT_THROW(packages.AddSpec("=/x"), std::invalid_argument);
  EXPECT_THROW(packages.AddList("a=/x:oops"), std::invalid_argument);
  ::setenv("VANTAGE_PACKAGE_PATH", "envpkg=/e", 1);
  PackagePaths from_env;
  from_env.AddFromEnvironment();
  ::unsetenv("VANTAGE_PACKAGE_PATH");
  ASSERT_EQ(from_env.entries().size(), 1U);
  EXPECT_EQ(from_env.Resolve("package://envpkg/f.dae", "."), std::filesystem::path("/e/f.dae"));
}

TEST(RobotModelTest, MissingMeshNamesTheUriAndTheResolvedPath) {
  TempDir dir;
  PackagePaths packages;
  packages.Add("my_pkg", dir.path());
  const std::string message = ErrorOf(MeshUrdf("package://my_pkg/meshes/absent.stl"), packages);
  EXPECT_THAT(message, HasSubstr("link 'a' visual mesh 'package://my_pkg/meshes/absent.stl'"));
  EXPECT_THAT(message, HasSubstr((dir.path() / "meshes/absent.stl").string()));
  EXPECT_THAT(message, HasSubstr("does not exist"));
  const std::string unknown = ErrorOf(MeshUrdf("package://nobody/m.stl"), packages);
  EXPECT_THAT(unknown, HasSubstr("names package 'nobody', which has no package path"));
  EXPECT_THAT(unknown, HasSubstr("known: my_pkg"));
  // A file that exists but is no mesh.
  std::ofstream(dir.path() / "junk.stl") << "not a mesh";
  EXPECT_THAT(ErrorOf(MeshUrdf("package://my_pkg/junk.stl"), packages),
              HasSubstr("mesh 'package://my_pkg/junk.stl'"));
  EXPECT_THAT(ErrorOf(MeshUrdf("x.stl")), HasSubstr("does not exist"));
}

TEST(RobotModelTest, LoadFileReportsAMissingFile) {
  try {
    RobotModel::LoadFile("/nonexistent/robot.urdf", PackagePaths());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
  }
}

// The upstream PR2 (../shared/reference/pr2/pr2.urdf): every link, joint and mesh.
TEST(RobotModelTest, LoadsTheUpstreamPr2Whole) {
  VANTAGE_REQUIRE_SHARED(shared);
  const std::filesystem::path root = shared / "reference" / "pr2";
  PackagePaths packages;
  packages.Add("pr2_description", root);
  const RobotModel model = RobotModel::LoadFile(root / "pr2.urdf", packages);
  EXPECT_EQ(model.links().size(), 91U);
  EXPECT_EQ(model.joints().size(), 90U);
  EXPECT_EQ(model.links()[0].name, "base_footprint");
  int counts[4] = {0, 0, 0, 0};
  for (const RobotJoint& joint : model.joints()) ++counts[static_cast<int>(joint.type)];
  EXPECT_EQ(counts[static_cast<int>(JointType::kFixed)], 45);
  EXPECT_EQ(counts[static_cast<int>(JointType::kRevolute)], 21);
  EXPECT_EQ(counts[static_cast<int>(JointType::kContinuous)], 19);
  EXPECT_EQ(counts[static_cast<int>(JointType::kPrismatic)], 5);
  int mesh_shapes = 0;
  int collision_meshes = 0;
  std::set<std::filesystem::path> files;
  for (const RobotLink& link : model.links()) {
    for (const auto* shapes : {&link.visuals, &link.collisions}) {
      for (const LinkShape& shape : *shapes) {
        ASSERT_TRUE(shape.mesh) << link.name;
        EXPECT_FALSE(shape.mesh->empty()) << link.name;
        if (shape.type == ShapeType::kMesh) {
          ++mesh_shapes;
          files.insert(shape.mesh_path);
          EXPECT_TRUE(std::filesystem::is_regular_file(shape.mesh_path));
        }
      }
    }
    for (const LinkShape& shape : link.collisions)
      collision_meshes += shape.type == ShapeType::kMesh;
  }
  EXPECT_EQ(collision_meshes, 37);  // SOURCE.md: 37 mesh collision geometries
  EXPECT_EQ(files.size(), 39U);     // 42 referenced files less the 3 textures
  EXPECT_GT(mesh_shapes, 37);
  // The Kinect2 mount is in millimetres, scaled by 0.001 in the URDF.
  const RobotLink& mount =
      model.links()[static_cast<std::size_t>(model.LinkIndex("head_mount_link"))];
  ASSERT_FALSE(mount.visuals.empty());
  const auto [lo, hi] = BoundingBox(*mount.visuals[0].mesh);
  EXPECT_LT((hi - lo).maxCoeff(), 0.5);
  // The laser frame height from the facts sheet, on the upstream model.
  JointValues q = model.ZeroConfiguration();
  const int laser = model.LinkIndex("laser_tilt_link");
  EXPECT_NEAR(model.LinkPoses(q)[static_cast<std::size_t>(laser)].translation().z(), 1.0477, 1e-3);
  q[static_cast<std::size_t>(model.JointIndex("torso_lift_joint"))] = 0.33;
  EXPECT_NEAR(model.LinkPoses(q)[static_cast<std::size_t>(laser)].translation().z(), 1.3777, 1e-3);
}

}  // namespace
}  // namespace vantage::sim
