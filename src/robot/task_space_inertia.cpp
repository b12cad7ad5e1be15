#include "impctl/robot/task_space_inertia.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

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

SpatialVector axis_direction(TaskAxis axis) noexcept { return SpatialVector::Unit(static_cast<int>(axis)); }

double apparent_mass(const RobotData& data, const SpatialVector& direction) noexcept {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (!(inertia_pivot_ratio(data) >= kMinInertiaPivotRatio)) return kNaN;
  // e's kind: translation if its top half carries it
  const int first = direction.head<3>().squaredNorm() >= direction.tail<3>().squaredNorm() ? 0 : 3;
  const double block = data.J_WE.middleRows(first, 3).norm();
  // J_WE^T e, and its norm, coefficient by coefficient (GCC 12 misreads Eigen's packets of a
  // bounded vector as uninitialised)
  const int n = static_cast<int>(data.J_WE.cols());
  JointVector jt_e(n);
  double jt_e_squared = 0.0;
  for (int i = 0; i < n; ++i) {
    jt_e(i) = data.J_WE.col(i).dot(direction);
    jt_e_squared += jt_e(i) * jt_e(i);
  }
  if (!(block > 0.0) || !(std::sqrt(jt_e_squared) / block >= kMinAxisMobility)) return kNaN;
  // m_e = 1 / (e^T J_WE H^-1 J_WE^T e)
  const JointVector h_inv_jt_e = Eigen::LDLT<JointMatrix>(data.H).solve(jt_e);
  double mobility = 0.0;
  for (int i = 0; i < n; ++i) mobility += jt_e(i) * h_inv_jt_e(i);
  const double mass = 1.0 / mobility;
  return std::isfinite(mass) && mass > 0.0 ? mass : kNaN;
}

bool ApparentMassRange::add(double m) noexcept {
  if (!(std::isfinite(m) && m > 0.0)) return false;
  min = std::min(min, m);
  max = std::max(max, m);
  log_sum += std::log(m);
  ++count;
  return true;
}

double ApparentMassRange::geometric_mean() const noexcept {
  return count > 0 ? std::exp(log_sum / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
}

double ApparentMassRange::extremes_geometric_mean() const noexcept {
  return count > 0 ? std::sqrt(min * max) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace impctl
