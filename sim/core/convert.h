#pragma once
/// @file
/// The one conversion seam between Bullet's types and the Eigen types used outside sim/.
///
/// Debian's Bullet is built in single precision (btScalar is float), so a round trip
/// Eigen → Bullet → Eigen rounds every coordinate to the nearest float; values exactly
/// representable as floats survive unchanged.

#include <LinearMath/btTransform.h>
#include <Eigen/Geometry>

namespace vantage::sim {

/// btVector3 (m) to Eigen, component by component.
Eigen::Vector3d ToEigen(const btVector3& v);
/// Eigen (m) to btVector3, each component rounded to btScalar.
btVector3 ToBullet(const Eigen::Vector3d& v);

/// btQuaternion to a unit Eigen quaternion (same rotation, same sign convention).
Eigen::Quaterniond ToEigen(const btQuaternion& q);
/// Eigen quaternion to btQuaternion (normalised first).
btQuaternion ToBullet(const Eigen::Quaterniond& q);

/// btTransform X_AB to Eigen::Isometry3d X_AB.
Eigen::Isometry3d ToEigen(const btTransform& X_AB);
/// Eigen::Isometry3d X_AB to btTransform X_AB. The linear part must be a rotation.
btTransform ToBullet(const Eigen::Isometry3d& X_AB);

}  // namespace vantage::sim
