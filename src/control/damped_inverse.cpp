#include "impctl/control/damped_inverse.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace impctl {

namespace {

// The smallest eigenvalue of a symmetric positive semi-definite m x m matrix A (m <= 6): in closed
// form for m <= 3, the sizes of a planar or translational task (an iterative QR on a 6-capacity
// matrix cost half of a planar DB-IC update: perf, docs/performance.md), by Eigen's iterative
// solver otherwise. For m = 2, lambda_min = det(A) / lambda_max with lambda_max the larger root
// of the characteristic polynomial (no cancellation in it), absolute error ~ eps lambda_max as
// the QR's.
double smallest_eigenvalue(const TaskMatrix& a) noexcept {
  switch (a.rows()) {
    case 1: return a(0, 0);
    case 2: {
      const double mean = 0.5 * (a(0, 0) + a(1, 1));
      const double half_gap = 0.5 * (a(0, 0) - a(1, 1));
      const double largest = mean + std::sqrt(half_gap * half_gap + a(0, 1) * a(1, 0));
      const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
      return largest > 0.0 ? det / largest : 0.0;
    }
    case 3: {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(Eigen::Matrix3d(a), Eigen::EigenvaluesOnly);
      return eig.eigenvalues()(0);  // ascending
    }
    default: {
      const Eigen::SelfAdjointEigenSolver<TaskMatrix> eig(a, Eigen::EigenvaluesOnly);
      return eig.eigenvalues()(0);
    }
  }
}

}  // namespace

DampedInverse::DampedInverse(const TaskJacobian& j, const JacobianDamping& rule) noexcept : j_(j) {
  const TaskMatrix jjt = j * j.transpose();
  const double smallest = smallest_eigenvalue(jjt);
  // fewer joints than task coordinates: J J^T is singular, sigma_min = 0
  c_.sigma_min = j.cols() < j.rows() ? 0.0 : std::sqrt(std::max(0.0, smallest));
  double lambda2 = 0.0;
  if (!(c_.sigma_min >= rule.singular_region)) {
    const double ratio = std::isfinite(c_.sigma_min) ? c_.sigma_min / rule.singular_region : 0.0;
    lambda2 = (1.0 - ratio * ratio) * rule.max_damping * rule.max_damping;
    c_.status = JacobianStatus::kNearSingular;
  }
  c_.damping = std::sqrt(lambda2);
  factorize(jjt + lambda2 * TaskMatrix::Identity(j.rows(), j.rows()));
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
  const double sigma = j.cols() < j.rows() ? 0.0 : std::sqrt(std::max(0.0, smallest_eigenvalue(scaled_jjt)));
  c_.sigma_min = rule.singular_region * sigma;
  double s = 0.0;
  if (!(sigma >= 1.0)) {
    s = std::isfinite(sigma) ? 1.0 - sigma * sigma : 1.0;
    c_.status = JacobianStatus::kNearSingular;
  }
  c_.damping = std::sqrt(s) * rule.max_damping;
  const TaskMatrix jjt = j * j.transpose();
  factorize(jjt + TaskMatrix((s * lambda2).asDiagonal()));
}

// A is symmetric positive semi-definite, so det(A) <= the product of its diagonal (Hadamard):
// their ratio near 0 means A is near singular (damping off, max_damping = 0, at a singular pose),
// where the cofactors would divide by ~0 and the LDLT, dropping the zero pivot, stays finite.
void DampedInverse::factorize(const TaskMatrix& a) noexcept {
  const int m = static_cast<int>(a.rows());
  const double diagonal = a.diagonal().prod();
  small_ = false;
  if (m <= 3 && diagonal > 0.0) {
    const double det = m == 1 ? a(0, 0) : (m == 2 ? Eigen::Matrix2d(a).determinant() : Eigen::Matrix3d(a).determinant());
    small_ = det > 1e-12 * diagonal;  // false for NaN too
  }
  if (!small_) {
    ldlt_.compute(a);
    return;
  }
  switch (m) {
    case 1: inverse_ = TaskMatrix::Constant(1, 1, 1.0 / a(0, 0)); break;
    case 2: inverse_ = Eigen::Matrix2d(a).inverse(); break;
    default: inverse_ = Eigen::Matrix3d(a).inverse(); break;
  }
}

}  // namespace impctl
