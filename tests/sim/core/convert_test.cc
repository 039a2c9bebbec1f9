#include "sim/core/convert.h"

#include <gtest/gtest.h>

#include <numbers>

namespace vantage::sim {
namespace {

TEST(Convert, VectorRoundTripIsExactForFloatValues) {
  const Eigen::Vector3d v(0.5, -1.25, 3.0);
  EXPECT_EQ(ToEigen(ToBullet(v)), v);
}

TEST(Convert, VectorRoundsToSinglePrecision) {
  const Eigen::Vector3d v(0.1, 0.2, 0.3);
  const Eigen::Vector3d back = ToEigen(ToBullet(v));
  EXPECT_EQ(back.x(), static_cast<double>(static_cast<btScalar>(0.1)));
  EXPECT_NEAR((back - v).norm(), 0.0, 1e-7);
}

TEST(Convert, TransformMapsPointsLikeBullet) {
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
  X_AB.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_AB.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const btTransform bt = ToBullet(X_AB);
  const btVector3 p_A = bt * btVector3(1, 0, 0);
  EXPECT_NEAR(p_A.x(), 1.0, 1e-7);
  EXPECT_NEAR(p_A.y(), 3.0, 1e-7);
  EXPECT_NEAR(p_A.z(), 3.0, 1e-7);
}

TEST(Convert, TransformRoundTripIsExactForAxisAlignedRotation) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // a quarter turn about z, exact in float
  X.translation() = Eigen::Vector3d(0.25, -0.5, 0.75);
  const Eigen::Isometry3d back = ToEigen(ToBullet(X));
  EXPECT_EQ(back.matrix(), X.matrix());
}

TEST(Convert, QuaternionKeepsTheRotation) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const btQuaternion bq = ToBullet(q);
  const Eigen::Quaterniond back = ToEigen(bq);
  EXPECT_NEAR(back.angularDistance(q), 0.0, 1e-6);
  // Bullet's own rotation of a vector agrees with Eigen's.
  const btVector3 r = quatRotate(bq, btVector3(1, 0, 0));
  const Eigen::Vector3d expected = q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((ToEigen(r) - expected).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace vantage::sim
