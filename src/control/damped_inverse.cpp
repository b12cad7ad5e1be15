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

}  // namespace impctl
