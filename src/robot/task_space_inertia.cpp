#include "impctl/robot/task_space_inertia.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace impctl {

TaskSpaceInertia task_space_inertia(const RobotData& data, const TaskAxes& axes) noexcept {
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

double axis_mobility(const RobotData& data, TaskAxis axis) noexcept {
  const int row = static_cast<int>(axis);
  const int first = row < 3 ? 0 : 3;
  const double block = data.J_WE.middleRows(first, 3).norm();
  return block > 0.0 ? data.J_WE.row(row).norm() / block : 0.0;
}

double inertia_pivot_ratio(const RobotData& data) noexcept {
  const Eigen::LDLT<JointMatrix> ldlt(data.H);
  const auto d = ldlt.vectorD();
  const double largest = d.maxCoeff();
  return largest > 0.0 && std::isfinite(largest) ? d.minCoeff() / largest : 0.0;
}

}  // namespace impctl
