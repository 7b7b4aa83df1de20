#pragma once
// The one place where Eigen meets Bullet. Only engine/*.cpp include this; every public
// engine header is Bullet-free.

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

static_assert(sizeof(btScalar) == 8, "quadsim needs Bullet built with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace quadsim {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline btVector3 to_bt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion to_bt(const Eigen::Quaterniond& q) { return {q.x(), q.y(), q.z(), q.w()}; }
inline btTransform to_bt(const Eigen::Quaterniond& q, const Eigen::Vector3d& p) {
  return btTransform(to_bt(q), to_bt(p));
}

inline Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Quaterniond to_eigen(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) out.row(r) = to_eigen(m.getRow(r)).transpose();
  return out;
}

}  // namespace quadsim
