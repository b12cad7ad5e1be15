#pragma once
// The rotation group SO(3): its exponential and logarithm, the only way impctl turns a rotation
// into three numbers and back.
//
//   exp(phi) = the rotation by |phi| about phi / |phi|          (Rodrigues)
//   log(R)   = theta a,  theta in [0, pi], a the unit axis       (the rotation vector)
//
// log goes through the unit quaternion (Eigen's, Shepperd's method), theta = 2 atan2(|v|, |w|)
// with the hemisphere w >= 0: accurate at theta -> 0 (no 1/sin theta) and at theta -> pi (no
// acos near -1). At theta = pi exactly, a and -a are the same rotation and either may be
// returned; |log R| never exceeds pi. Orientation errors are log(R_a R_b^T): never Euler angles,
// never the difference of quaternions' components.
//
// Real-time safe: yes (fixed-size types, no allocation).

#include <Eigen/Geometry>

namespace impctl {

/// [phi]_x, the matrix of phi x (.)
inline Eigen::Matrix3d skew(const Eigen::Vector3d& phi) noexcept {
  Eigen::Matrix3d s;
  s << 0.0, -phi.z(), phi.y(), phi.z(), 0.0, -phi.x(), -phi.y(), phi.x(), 0.0;
  return s;
}

/// exp(phi): the rotation matrix of the rotation vector phi [rad]
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& phi) noexcept {
  const double theta = phi.norm();
  if (!(theta > 0.0)) return Eigen::Matrix3d::Identity() + skew(phi);  // exact to first order; NaN propagates
  return Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
}

/// log(R): the rotation vector of R, |log R| <= pi [rad]. R need not be exactly orthonormal
/// (its nearest rotation, through the normalised quaternion).
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) noexcept {
  Eigen::Quaterniond quat(R);
  quat.normalize();
  const double vector_norm = quat.vec().norm();
  const double w = quat.w();
  if (!(vector_norm > 0.0)) return Eigen::Vector3d::Zero() + 0.0 * quat.vec();  // identity; NaN propagates
  const double theta = 2.0 * std::atan2(vector_norm, std::abs(w));
  return (w < 0.0 ? -theta : theta) / vector_norm * quat.vec();
}

/// log(R_a R_b^T): the rotation, in the frame both are expressed in, that takes b to a [rad]
inline Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) noexcept {
  return so3_log(R_a * R_b.transpose());
}

}  // namespace impctl
