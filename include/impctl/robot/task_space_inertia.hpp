#pragma once
// The end effector's inertia as the task sees it (Khatib's operational-space inertia):
//
//   Lambda = (J_task H^-1 J_task^T)^-1      [kg for translation, kg m^2 for rotation]
//
// the mass that a force along a task axis meets, what DB-IC reshapes to the desired M. Its
// eigenvectors are the principal axes: the end effector is heaviest along the first (largest
// eigenvalue). Real-time safe: yes (fixed-capacity types, no allocation).

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "impctl/robot/robot_data.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct TaskSpaceInertia {
  TaskMatrix lambda;             ///< Lambda, size m x m (m task axes)
  TaskVector principal_values;   ///< Lambda's eigenvalues, largest first
  TaskMatrix principal_axes;     ///< the matching unit eigenvectors, as columns, in task coordinates
  /// J_task H^-1 J_task^T's smallest over largest eigenvalue: 0 at a singular pose, where the
  /// inertia along some task axis is unbounded (then lambda is not finite)
  double inverse_condition = 0.0;
};

/// Preconditions: data.dynamics_valid (H is for data.q); axes not wider than the robot can move.
inline TaskSpaceInertia task_space_inertia(const RobotData& data, const TaskAxes& axes) noexcept {
  TaskSpaceInertia out;
  const TaskJacobian j = axes.select_rows(data.J_WE);
  const Eigen::LDLT<JointMatrix> h_ldlt(data.H);
  // J H^-1 J^T, through one factorisation of H
  const TaskJacobian h_inv_jt = h_ldlt.solve(j.transpose()).transpose();
  const TaskMatrix mobility = j * h_inv_jt.transpose();
  const Eigen::SelfAdjointEigenSolver<TaskMatrix> eig(mobility);
  const int m = axes.size();
  const double largest = eig.eigenvalues()(m - 1);
  const double smallest = eig.eigenvalues()(0);
  out.inverse_condition = largest > 0.0 ? std::max(0.0, smallest) / largest : 0.0;
  // Lambda's eigenvalues are 1 / mobility's: mobility's smallest is Lambda's largest
  out.principal_values.resize(m);
  out.principal_axes.resize(m, m);
  for (int i = 0; i < m; ++i) {
    out.principal_values(i) = 1.0 / eig.eigenvalues()(i);
    out.principal_axes.col(i) = eig.eigenvectors().col(i);
  }
  out.lambda = out.principal_axes * out.principal_values.asDiagonal() * out.principal_axes.transpose();
  return out;
}

}  // namespace impctl
