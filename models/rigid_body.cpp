#include "quadsim/models/rigid_body.hpp"

#include <cmath>

namespace quadsim {

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& eta) {
  return Eigen::AngleAxisd(eta[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(eta[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(eta[0], Eigen::Vector3d::UnitX());
}

Eigen::Matrix3d rotation_from_euler(const EulerAngles& eta) { return quaternion_from_euler(eta).toRotationMatrix(); }

EulerAngles euler_from_rotation(const Eigen::Matrix3d& R) {
  // R(2,0) = -sin(theta); R(2,1) = cos(theta) sin(phi); R(2,2) = cos(theta) cos(phi).
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double theta = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return {phi, theta, psi};
}

Eigen::Matrix3d euler_rates_to_body_rates(const EulerAngles& eta) {
  const double sp = std::sin(eta[0]), cp = std::cos(eta[0]);
  const double st = std::sin(eta[1]), ct = std::cos(eta[1]);
  Eigen::Matrix3d W;
  W << 1.0, 0.0, -st,    //
      0.0, cp, ct * sp,  //
      0.0, -sp, ct * cp;
  return W;
}

Eigen::Matrix3d body_rates_to_euler_rates(const EulerAngles& eta) {
  const double sp = std::sin(eta[0]), cp = std::cos(eta[0]);
  const double ct = std::cos(eta[1]), tt = std::tan(eta[1]);
  Eigen::Matrix3d Winv;
  Winv << 1.0, sp * tt, cp * tt,  //
      0.0, cp, -sp,               //
      0.0, sp / ct, cp / ct;
  return Winv;
}

}  // namespace quadsim
