#pragma once
// Inverse kinematics q = L^-1(x) by damped least squares, for any FixedRobotModel.
//
//   q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x - L(q_k))
//
// from a given configuration (the seed), until |x - L(q)| < tolerance. A robot with an analytic
// inverse (the planar arm) offers its own through FixedRobotModel::inverse_kinematics; this is the
// fallback for any serial robot. Real-time safe: yes.

#include "impctl/robot/fixed_robot_model.hpp"

namespace impctl {

template <int Nq, int Nx>
IkResult<Nq> inverse_kinematics_dls(const FixedRobotModel<Nq, Nx>& robot, const Eigen::Matrix<double, Nx, 1>& x,
                                    const Eigen::Matrix<double, Nq, 1>& seed, const DlsSettings& s = {}) noexcept {
  return robot.inverse_kinematics_dls(x, seed, s);
}

}  // namespace impctl
