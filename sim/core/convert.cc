#include "sim/core/convert.h"

namespace vantage::sim {

Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btVector3 ToBullet(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}

Eigen::Quaterniond ToEigen(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

btQuaternion ToBullet(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  return {static_cast<btScalar>(n.x()), static_cast<btScalar>(n.y()), static_cast<btScalar>(n.z()),
          static_cast<btScalar>(n.w())};
}

Eigen::Isometry3d ToEigen(const btTransform& X_AB) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = X_AB.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R[r][c];
  }
  X.translation() = ToEigen(X_AB.getOrigin());
  return X;
}

btTransform ToBullet(const Eigen::Isometry3d& X_AB) {
  const Eigen::Matrix3d& R = X_AB.linear();
  btMatrix3x3 basis(static_cast<btScalar>(R(0, 0)), static_cast<btScalar>(R(0, 1)),
                    static_cast<btScalar>(R(0, 2)), static_cast<btScalar>(R(1, 0)),
                    static_cast<btScalar>(R(1, 1)), static_cast<btScalar>(R(1, 2)),
                    static_cast<btScalar>(R(2, 0)), static_cast<btScalar>(R(2, 1)),
                    static_cast<btScalar>(R(2, 2)));
  return btTransform(basis, ToBullet(Eigen::Vector3d(X_AB.translation())));
}

}  // namespace vantage::sim
