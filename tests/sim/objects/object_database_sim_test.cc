// The sim side of the object database: the committed assets equal a fresh regeneration byte for
// byte; meshes are watertight and in the frame O; every stable pose rests in Bullet; every grasp
// closes on the object (checked here independently with Bullet's collision queries).

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "common/point_grid.h"
#include "planner/objects/object_database.h"
#include "sim/core/convert.h"
#include "sim/objects/class_catalog.h"
#include "sim/objects/database_entry.h"
#include "sim/objects/generator.h"
#include "sim/objects/grasps.h"
#include "sim/objects/mesh_tools.h"
#include "sim/objects/stable_poses.h"
#include "tests/test_support.h"

namespace vantage::sim {
namespace {

namespace fs = std::filesystem;

fs::path Assets() { return testing::SourceDir() / "assets" / "objects"; }

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> FilesUnder(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root));
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ObjectAssetsTest, RegenerationEqualsCommittedAssets) {
  const fs::path out = fs::temp_directory_path() / "vantage_objects_regenerated";
  fs::remove_all(out);
  const std::vector<ClassSpec> catalog = LoadClassCatalog(DefaultClassCatalogFile());
  for (const ClassSpec& spec : catalog) {
    WriteDatabaseEntry(BuildDatabaseEntry(GenerateModel(spec)), out / spec.name);
  }
  std::vector<fs::path> committed;
  for (const fs::path& f : FilesUnder(Assets())) {
    // Only the generated classes; imported ones (if a user added some) are not regenerated.
    const std::string cls = f.begin()->string();
    if (std::any_of(catalog.begin(), catalog.end(),
                    [&](const ClassSpec& s) { return s.name == cls; })) {
      committed.push_back(f);
    }
  }
  ASSERT_EQ(FilesUnder(out), committed);
  for (const fs::path& f : committed) {
    EXPECT_TRUE(ReadBytes(out / f) == ReadBytes(Assets() / f))
        << f << " differs from a fresh `vantage objects generate`; regenerate the assets";
  }
  fs::remove_all(out);
}

TEST(ObjectAssetsTest, MeshesAreWatertightAndInFrameO) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  for (const planner::ObjectClass& c : db.classes()) {
    SCOPED_TRACE(c.name);
    const TriangleMesh mesh = LoadObjectMesh(c);  // throws unless closed and manifold
    EXPECT_LT(mesh.triangles.size(), 6000U);
    const auto box = BoundingBox(mesh);
    EXPECT_NEAR(box[0].z(), 0.0, 1e-6);  // resting face on z = 0
    EXPECT_TRUE((box[1] - box[0]).isApprox(c.extent_m, 1e-3));
    // The resting face (vertices on z = 0) is centred on the origin.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& v : mesh.vertices_M) {
      if (std::abs(v.z()) < 1e-9) {
        centre += v;
        ++n;
      }
    }
    ASSERT_GT(n, 2);
    EXPECT_LT((centre / n).norm(), 1e-6);
    // The centre of mass in object.yaml is the mesh's (uniform density).
    EXPECT_LT((ComputeMassProperties(mesh).com_M - c.com_O).norm(), 1e-4);
    // The convex pieces are convex and cover the mesh's hull (same support along many
    // directions).
    const std::vector<TriangleMesh> pieces = LoadConvexPieces(c);
    for (int k = 0; k < 26; ++k) {
      const Eigen::Vector3d d =
          Eigen::Vector3d((k % 3) - 1.0, ((k / 3) % 3) - 1.0, ((k / 9) % 3) - 1.0 + (k == 13))
              .normalized();
      double mesh_support = -1e9, piece_support = -1e9;
      for (const auto& v : mesh.vertices_M) mesh_support = std::max(mesh_support, v.dot(d));
      for (const auto& p : pieces) {
        for (const auto& v : p.vertices_M) piece_support = std::max(piece_support, v.dot(d));
      }
      EXPECT_NEAR(mesh_support, piece_support, 1e-5) << "direction " << d.transpose();
    }
  }
}

// Issue acceptance: dropped from 1 cm in each stable pose, the object ends within 2° of it.
TEST(ObjectAssetsTest, EveryStablePoseRestsInBullet) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  for (const planner::ObjectClass& c : db.classes()) {
    const std::vector<TriangleMesh> pieces = LoadConvexPieces(c);
    std::optional<Eigen::Vector3d> axis;
    if (std::all_of(c.cloud.label.begin(), c.cloud.label.end(), [&](int l) {
          return c.Symmetry(l).type == planner::SymmetryType::kRevolution;
        })) {
      axis = c.Symmetry(c.cloud.label.front()).axis_O;
    }
    for (std::size_t i = 0; i < c.stable_poses.size(); ++i) {
      const DropResult r = DropOnPlane(pieces, c.com_O, c.mass_kg, c.stable_poses[i], 0.01, axis);
      EXPECT_LE(r.tilt_error_rad, kStablePoseTolerance_rad) << c.name << " pose " << i;
      EXPECT_LT(std::abs(r.final_height_error_m), 0.003) << c.name << " pose " << i;
      EXPECT_LT(r.final_speed_m_s, 0.01) << c.name << " pose " << i;
    }
  }
}

// An independent check of every grasp with Bullet: the open gripper's boxes touch nothing; each
// pad, moved along the closing direction, first meets the object before the middle, with the
// surface normal facing it; and the pads moved 2 mm past their first contact do touch it.
class BulletGraspCheck {
 public:
  explicit BulletGraspCheck(const TriangleMesh& mesh) {
    for (const auto& v : mesh.vertices_M) vertices_.push_back(ToBullet(v));
    for (const auto& t : mesh.triangles) {
      for (const auto i : t) indices_.push_back(static_cast<int>(i));
    }
    array_ = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), indices_.data(), 3 * sizeof(int),
        static_cast<int>(vertices_.size()), &vertices_[0][0], sizeof(btVector3));
    shape_ = std::make_unique<btBvhTriangleMeshShape>(array_.get(), true);
    shape_->setMargin(0.0F);
    object_.setCollisionShape(shape_.get());
    world_.addCollisionObject(&object_);
  }
  ~BulletGraspCheck() { world_.removeCollisionObject(&object_); }

  bool BoxTouches(const Eigen::Isometry3d& X_OG, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) {
    btBoxShape box(ToBullet(0.5 * (hi - lo)));
    box.setMargin(0.0F);
    btCollisionObject probe;
    probe.setCollisionShape(&box);
    Eigen::Isometry3d X = X_OG;
    X.translation() += X_OG.linear() * (0.5 * (hi + lo));
    probe.setWorldTransform(ToBullet(X));
    struct Count : btCollisionWorld::ContactResultCallback {
      int n = 0;
      btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int,
                               const btCollisionObjectWrapper*, int, int) override {
        if (p.getDistance() < 0.0F) ++n;
        return 0;
      }
    } count;
    world_.contactPairTest(&probe, &object_, count);
    return count.n > 0;
  }

  // Distance along dir to the first mesh hit, and the hit normal.
  std::optional<std::pair<double, Eigen::Vector3d>> Ray(const Eigen::Vector3d& from,
                                                        const Eigen::Vector3d& dir, double len) {
    const btVector3 a = ToBullet(from), b = ToBullet(from + len * dir);
    btCollisionWorld::ClosestRayResultCallback cb(a, b);
    world_.rayTest(a, b, cb);
    if (!cb.hasHit()) return std::nullopt;
    return std::make_pair(static_cast<double>(cb.m_closestHitFraction) * len,
                          ToEigen(cb.m_hitNormalWorld).normalized());
  }

 private:
  std::vector<btVector3> vertices_;
  std::vector<int> indices_;
  std::unique_ptr<btTriangleIndexVertexArray> array_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  btCollisionObject object_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_{&dispatcher_, &broadphase_, &config_};
};

TEST(ObjectAssetsTest, EveryGraspClosesOnTheObject) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  for (const planner::ObjectClass& c : db.classes()) {
    const TriangleMesh mesh = LoadObjectMesh(c);
    // Bullet's triangle-mesh contacts use the surface, so test the boxes against the closed
    // shells' outer surface only where the body and handles do not overlap: the generator's
    // shells are disjoint outside the handle roots, which no gripper box reaches.
    BulletGraspCheck bullet(mesh);
    for (const planner::Grasp& g : c.grasps) {
      SCOPED_TRACE(c.name + " " + g.name);
      ASSERT_LE(g.opening_m, planner::kMaxGripperOpening_m);
      for (const GripperBox& box : GripperBoxes(g.opening_m)) {
        EXPECT_FALSE(bullet.BoxTouches(g.X_OG, box.lo, box.hi)) << box.name;
      }
      const Eigen::Vector3d y = g.X_OG.linear().col(1);
      double travel[2] = {1e9, 1e9};
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        std::vector<std::pair<double, Eigen::Vector3d>> hits;
        for (double px = kPadXMin_m + 0.004; px <= kPadXMax_m - 0.004 + 1e-9; px += 0.005) {
          for (double pz = -0.008; pz <= 0.008 + 1e-9; pz += 0.004) {
            const auto hit = bullet.Ray(g.X_OG * Eigen::Vector3d(px, sign * 0.5 * g.opening_m, pz),
                                        -sign * y, g.opening_m);
            if (hit) hits.push_back(*hit);
          }
        }
        ASSERT_FALSE(hits.empty()) << "pad " << side << " closes on nothing";
        for (const auto& h : hits) travel[side] = std::min(travel[side], h.first);
        EXPECT_LT(travel[side], 0.5 * g.opening_m)
            << "pad " << side << " meets nothing before the middle";
        // The contact patch (hits within 1 mm of the first contact, the generator's rule; 1.5
        // mm here for Bullet's single-precision distances) holds a face inside the friction
        // cone (Bullet reports the triangle normal facing the ray).
        double best = 0.0;
        for (const auto& h : hits) {
          if (h.first <= travel[side] + 0.0015) best = std::max(best, std::abs(h.second.dot(y)));
        }
        EXPECT_GE(best, std::cos(GraspOptions().friction_cone_rad) - 1e-3) << "pad " << side;
      }
      EXPECT_LT(travel[0] + travel[1], g.opening_m) << "the pads would meet";
      // Closed 2 mm past first contact, each pad touches the object.
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const double inner = 0.5 * g.opening_m - travel[side] - 0.002;
        const Eigen::Vector3d lo(kPadXMin_m, sign > 0 ? inner : -inner - 0.015, -kPadHalfHeight_m);
        const Eigen::Vector3d hi(kPadXMax_m, sign > 0 ? inner + 0.015 : -inner, kPadHalfHeight_m);
        EXPECT_TRUE(bullet.BoxTouches(g.X_OG, lo, hi)) << "pad " << side << " closed";
      }
    }
  }
}

TEST(GraspCheckTest, RejectsGraspsThatCannotHold) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  const planner::ObjectClass& mug = db.Find("mug");
  const TriangleMesh mesh = LoadObjectMesh(mug);
  const MeshRaycaster rays(mesh);
  std::mt19937_64 rng(3);
  std::vector<Eigen::Vector3d> dense;
  for (const SurfacePoint& s : SampleSurface(mesh, 60000, rng)) dense.push_back(s.p_M);
  dense.insert(dense.end(), mesh.vertices_M.begin(), mesh.vertices_M.end());
  const common::PointGrid grid(dense, 0.01);
  GraspTarget target;
  target.mesh = &mesh;
  target.rays = &rays;
  target.dense = &grid;
  ASSERT_FALSE(mug.grasps.empty());
  planner::Grasp g = mug.grasps.front();
  // The committed grasps pass this checker too (the shells overlap only inside the wall).
  target.on_surface = [&](const Eigen::Vector3d&, std::uint32_t) { return true; };
  planner::Grasp far = g;
  far.X_OG.translation() += Eigen::Vector3d(0.5, 0.0, 0.0);
  EXPECT_EQ(CheckGrasp(target, far), "a pad closes on nothing");
  planner::Grasp wide = g;
  wide.opening_m = 0.12;
  EXPECT_NE(CheckGrasp(target, wide).find("outside (0, 0.09]"), std::string::npos);
  planner::Grasp inside = g;
  inside.X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);  // palm in the mug's middle
  inside.X_OG.linear() = Eigen::Matrix3d::Identity();
  inside.opening_m = 0.02;
  EXPECT_FALSE(CheckGrasp(target, inside).empty());
}

// Issue: a grasp is usable in a stable pose only if the open gripper stays above the table. An
// independent check of object.yaml's usable_grasps: the corners of every gripper box, at the
// grasp and every 1 cm along its last 10 cm of approach, with the object resting in the pose.
TEST(ObjectAssetsTest, UsableGraspsKeepTheGripperAboveTheTable) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  for (const planner::ObjectClass& c : db.classes()) {
    for (int i = 0; i < static_cast<int>(c.stable_poses.size()); ++i) {
      const planner::StablePose& pose = c.stable_poses[i];
      for (int g = 0; g < static_cast<int>(c.grasps.size()); ++g) {
        SCOPED_TRACE(c.name + " pose " + std::to_string(i) + " " + c.grasps[g].name);
        double lowest = 1e9;
        for (int step = 0; step <= 10; ++step) {
          Eigen::Isometry3d X_PG = pose.X_PO() * c.grasps[g].X_OG;
          X_PG.translation() -= 0.01 * step * X_PG.linear().col(0);
          for (const GripperBox& box : GripperBoxes(c.grasps[g].opening_m)) {
            for (int k = 0; k < 8; ++k) {
              const Eigen::Vector3d corner(k & 1 ? box.hi.x() : box.lo.x(),
                                           k & 2 ? box.hi.y() : box.lo.y(),
                                           k & 4 ? box.hi.z() : box.lo.z());
              lowest = std::min(lowest, (X_PG * corner).z());
            }
          }
        }
        EXPECT_NEAR(GripperClearanceAbovePlane(c.grasps[g], pose.X_PO(), 0.10), lowest, 1e-12);
        EXPECT_EQ(c.GraspUsableInPose(i, g), lowest >= 0.0) << "lowest point " << lowest << " m";
      }
    }
    // Standing upright (the identity pose), every class but the plate can be grasped. A plate
    // lying flat cannot: its rim is 24 mm high, and every antipodal grasp on it puts a pad or the
    // finger links at least 1.9 mm below the table top (measured).
    if (c.name == "plate") {
      for (const planner::StablePose& p : c.stable_poses) EXPECT_TRUE(p.grasp_indices.empty());
      continue;
    }
    EXPECT_TRUE(std::any_of(c.stable_poses.begin(), c.stable_poses.end(),
                            [](const planner::StablePose& p) {
                              return p.R_PO.isIdentity(1e-9) && !p.grasp_indices.empty();
                            }))
        << c.name;
  }
}

TEST(GraspCheckTest, GripperClearanceOnExactPoses) {
  planner::Grasp g;
  g.opening_m = 0.05;
  // Approaching straight down (x of G = −z) with the tool frame 5 cm up: the fingertip pads'
  // front (x = 0.019 m) is the lowest point; retracting lifts the gripper.
  g.X_OG.linear() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  g.X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  EXPECT_NEAR(GripperClearanceAbovePlane(g, Eigen::Isometry3d::Identity(), 0.10), 0.031, 1e-12);
  // Approaching straight up from 30 cm: the palm's back (x = −0.151 m) 10 cm further back.
  g.X_OG.linear() << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  g.X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.30);
  EXPECT_NEAR(GripperClearanceAbovePlane(g, Eigen::Isometry3d::Identity(), 0.10), 0.049, 1e-12);
  EXPECT_NEAR(GripperClearanceAbovePlane(g, Eigen::Isometry3d::Identity(), 0.0), 0.149, 1e-12);
  // Horizontal at 2 cm, fingers closing sideways: the finger links reach 2.8 cm down and cut it.
  g.X_OG = Eigen::Isometry3d::Identity();
  g.X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.02);
  EXPECT_NEAR(GripperClearanceAbovePlane(g, Eigen::Isometry3d::Identity(), 0.10), -0.008, 1e-12);
  // The object's pose on the plane lifts everything with it.
  Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity();
  X_PO.translation().z() = 0.01;
  EXPECT_NEAR(GripperClearanceAbovePlane(g, X_PO, 0.10), 0.002, 1e-12);
}

// Issue: the frying pan also rests upside down, on its rim and the end of its handle (the
// handle rises 12° from below the rim, so its end stands 34 mm proud of the rim plane): a
// support polygon from the rim to the handle's end, about which the centre of mass (27 mm
// towards the handle) lies well inside. The hull's faces there meet at a ridge of 0.6° that the
// centre of mass sits on; both are one support facet.
TEST(StablePosesTest, FryingPanAlsoRestsUpsideDownOnRimAndHandle) {
  const planner::ObjectDatabase db = planner::ObjectDatabase::Load(Assets());
  const planner::ObjectClass& pan = db.Find("frying_pan");
  ASSERT_EQ(pan.stable_poses.size(), 2U);
  EXPECT_TRUE(pan.stable_poses[0].R_PO.isIdentity(1e-9));
  const planner::StablePose& flipped = pan.stable_poses[1];
  const Eigen::Vector3d down_O = flipped.R_PO.transpose() * -Eigen::Vector3d::UnitZ();
  // Tilted towards the handle by atan(34 mm / 420 mm) ≈ 4.7°.
  const double tilt_deg = std::acos(down_O.z()) * 180.0 / 3.14159265358979;
  EXPECT_NEAR(tilt_deg, 4.7, 0.5);
  EXPECT_LT(down_O.x(), 0.0);
  EXPECT_GT(flipped.probability, 0.2);
  // It rests on the rim far from the handle and on the handle's end.
  const TriangleMesh mesh = LoadObjectMesh(pan);
  double x_min = 1e9, x_max = -1e9;
  for (const auto& v : mesh.vertices_M) {
    if ((flipped.X_PO() * v).z() < 0.001) {
      x_min = std::min(x_min, v.x());
      x_max = std::max(x_max, v.x());
    }
  }
  EXPECT_LT(x_min, -0.11);
  EXPECT_GT(x_max, 0.29);
}

TEST(StablePosesTest, ShallowRidgeIsOneRestingFacet) {
  // A block 0.1 × 0.08 × 0.05 m whose bottom is a V of two faces meeting at a ridge along x,
  // 0.3° from flat. The centre of mass lies above the ridge, on the edge of both faces: alone,
  // neither holds it 1 mm inside; merged, they do, and the block rests on its bottom.
  const double rise = 0.04 * std::tan(0.3 * 3.14159265358979 / 180.0);
  std::vector<Eigen::Vector3d> corners;
  for (const double x : {-0.05, 0.05}) {
    corners.emplace_back(x, 0.0, 0.0);
    for (const double y : {-0.04, 0.04}) {
      corners.emplace_back(x, y, rise);
      corners.emplace_back(x, y, 0.05);
    }
  }
  const TriangleMesh block = ConvexHullMesh(corners);
  const Eigen::Vector3d com = ComputeMassProperties(block).com_M;
  ASSERT_NEAR(com.y(), 0.0, 1e-12);
  const auto rests_on_bottom = [](const std::vector<planner::StablePose>& poses) {
    return std::any_of(poses.begin(), poses.end(), [](const planner::StablePose& p) {
      return (p.R_PO.transpose() * -Eigen::Vector3d::UnitZ()).z() < -1.0 + 1e-7;
    });
  };
  StablePoseOptions options;
  options.min_probability = 0.0;
  EXPECT_TRUE(rests_on_bottom(ComputeStablePoses(block, com, options)));
  options.ridge_merge_rad = 0.0;
  EXPECT_FALSE(rests_on_bottom(ComputeStablePoses(block, com, options)));
}

TEST(StablePosesTest, BoxRestsOnItsSixFacesLargestFirst) {
  // A 0.1 × 0.2 × 0.3 box with its centre of mass at the centre rests on each face; the faces
  // with the lowest centre of mass (the 0.2 × 0.3 ones) catch the most drops.
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.1, 0.2, 0.3));
  StablePoseOptions options;
  options.min_probability = 0.0;
  options.merge_angle_rad = 0.01;
  const auto poses = ComputeStablePoses(box, Eigen::Vector3d::Zero(), options);
  ASSERT_EQ(poses.size(), 6U);
  double total = 0.0;
  for (const auto& p : poses) total += p.probability;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(poses[0].z_m, 0.05, 1e-9);
  EXPECT_NEAR(poses[5].z_m, 0.15, 1e-9);
  EXPECT_GT(poses[0].probability, poses[5].probability);
  // Every pose's resting face is on the plane: the lowest vertex sits at z = 0.
  for (const auto& p : poses) {
    double lowest = 1e9;
    for (const auto& v : box.vertices_M) lowest = std::min(lowest, (p.X_PO() * v).z());
    EXPECT_NEAR(lowest, 0.0, 1e-9);
  }
}

TEST(StablePosesTest, CentreOfMassNearAnEdgeTipsTheBoxOver) {
  // 0.02 × 0.02 × 0.3 with the mass 0.2 mm from the +x side: only the faces normal to x hold it.
  const auto poses = ComputeStablePoses(MakeBoxMesh(Eigen::Vector3d(0.02, 0.02, 0.3)),
                                        Eigen::Vector3d(0.0098, 0.0, 0.14));
  ASSERT_FALSE(poses.empty());
  for (const auto& p : poses) {
    const Eigen::Vector3d down_O = p.R_PO.transpose() * -Eigen::Vector3d::UnitZ();
    EXPECT_NEAR(std::abs(down_O.x()), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace vantage::sim
