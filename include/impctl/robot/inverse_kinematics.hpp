#pragma once
// Inverse kinematics q = L^-1(x) by damped least squares, for any RobotModel.
//
//   q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x - L(q_k))
//
// from a given configuration (the seed), until |x - L(q)| < tolerance. A robot with an analytic
// inverse (the planar arm) offers its own; this is the fallback for any serial robot.
// Real-time safe: yes (fixed iterations at most, fixed-size types, no allocation).

#include <Eigen/Cholesky>

#include "impctl/robot/robot_model.hpp"

namespace impctl {

enum class IkStatus {
  kOk,            ///< |x - L(q)| <= tolerance
  kOutOfReach,    ///< x lies outside the workspace; q is the nearest configuration found
  kNotConverged,  ///< iterations exhausted; q is the best found
};

constexpr const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kNotConverged: return "not_converged";
  }
  return "?";
}

template <int Nq>
struct IkResult {
  Eigen::Matrix<double, Nq, 1> q;
  IkStatus status = IkStatus::kNotConverged;
  double residual = 0.0;  ///< |x - L(q)| [m]
  int iterations = 0;
};

struct DlsSettings {
  double damping = 1e-3;    ///< lambda [m]
  double tolerance = 1e-10; ///< on |x - L(q)| [m]
  int max_iterations = 100;
};

template <int Nq, int Nx>
IkResult<Nq> inverse_kinematics_dls(const RobotModel<Nq, Nx>& robot, const Eigen::Matrix<double, Nx, 1>& x,
                                    const Eigen::Matrix<double, Nq, 1>& seed, const DlsSettings& s = {}) noexcept {
  IkResult<Nq> r;
  r.q = seed;
  Eigen::Matrix<double, Nx, 1> error = x - robot.forward_kinematics(r.q);
  double previous = error.norm();
  int stalled = 0;
  for (r.iterations = 0; r.iterations < s.max_iterations; ++r.iterations) {
    r.residual = error.norm();
    if (r.residual <= s.tolerance) {
      r.status = IkStatus::kOk;
      return r;
    }
    const Eigen::Matrix<double, Nx, Nq> j = robot.jacobian(r.q);
    const Eigen::Matrix<double, Nx, Nx> jjt =
        j * j.transpose() + s.damping * s.damping * Eigen::Matrix<double, Nx, Nx>::Identity();
    r.q += j.transpose() * jjt.ldlt().solve(error);
    error = x - robot.forward_kinematics(r.q);
    // a residual that stops shrinking while far from zero: the target is out of reach
    stalled = error.norm() > 0.999 * previous ? stalled + 1 : 0;
    previous = error.norm();
    if (stalled >= 5 && previous > 1e3 * s.tolerance) {
      r.residual = previous;
      r.status = IkStatus::kOutOfReach;
      return r;
    }
  }
  r.residual = error.norm();
  r.status = r.residual <= s.tolerance ? IkStatus::kOk : IkStatus::kNotConverged;
  return r;
}

}  // namespace impctl
