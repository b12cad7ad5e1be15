#include "impctl/control/damped_inverse.hpp"

#include <Eigen/Eigenvalues>

namespace impctl {

DampedInverse::DampedInverse(const TaskJacobian& j, const JacobianDamping& rule) noexcept : j_(j) {
  const TaskMatrix jjt = j * j.transpose();
  const Eigen::SelfAdjointEigenSolver<TaskMatrix> eig(jjt, Eigen::EigenvaluesOnly);
  const double smallest = eig.eigenvalues()(0);  // ascending
  // fewer joints than task coordinates: J J^T is singular, sigma_min = 0
  c_.sigma_min = j.cols() < j.rows() ? 0.0 : std::sqrt(std::max(0.0, smallest));
  double lambda2 = 0.0;
  if (!(c_.sigma_min >= rule.singular_region)) {
    const double ratio = std::isfinite(c_.sigma_min) ? c_.sigma_min / rule.singular_region : 0.0;
    lambda2 = (1.0 - ratio * ratio) * rule.max_damping * rule.max_damping;
    c_.status = JacobianStatus::kNearSingular;
  }
  c_.damping = std::sqrt(lambda2);
  ldlt_.compute(jjt + lambda2 * TaskMatrix::Identity(j.rows(), j.rows()));
}

DampedInverse::DampedInverse(const TaskJacobian& j, const JacobianDamping& rule, const TaskAxes& axes) noexcept
    : DampedInverse(axes.translational_only() ? DampedInverse(j, rule) : DampedInverse(j, rule, axes, 0)) {}

DampedInverse::DampedInverse(const TaskJacobian& j, const JacobianDamping& rule, const TaskAxes& axes, int) noexcept
    : j_(j) {
  const int m = static_cast<int>(j.rows());
  TaskVector inverse_region(m), lambda2(m);
  for (int i = 0; i < m; ++i) {
    const bool rotational = axes.row(i) >= 3;
    inverse_region(i) = 1.0 / (rotational ? rule.singular_region_rotation : rule.singular_region);
    const double l = rotational ? rule.max_damping_rotation : rule.max_damping;
    lambda2(i) = l * l;
  }
  // J~ = diag(1/epsilon) J
  const TaskJacobian scaled = inverse_region.asDiagonal() * j;
  const TaskMatrix scaled_jjt = scaled * scaled.transpose();
  const Eigen::SelfAdjointEigenSolver<TaskMatrix> eig(scaled_jjt, Eigen::EigenvaluesOnly);
  const double sigma = j.cols() < j.rows() ? 0.0 : std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  c_.sigma_min = rule.singular_region * sigma;
  double s = 0.0;
  if (!(sigma >= 1.0)) {
    s = std::isfinite(sigma) ? 1.0 - sigma * sigma : 1.0;
    c_.status = JacobianStatus::kNearSingular;
  }
  c_.damping = std::sqrt(s) * rule.max_damping;
  const TaskMatrix jjt = j * j.transpose();
  ldlt_.compute(jjt + TaskMatrix((s * lambda2).asDiagonal()));
}

}  // namespace impctl
