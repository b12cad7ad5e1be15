#pragma once
// Checks of a matrix-valued parameter, each appending one ParamError naming the field: finite,
// symmetric (to 1e-12 relative), and positive definite (the impedance's M, B, K) or positive
// semi-definite (a PD law's gains, where zero is legal). Not real-time: configuration only.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <string>

#include "impctl/param_error.hpp"

namespace impctl {

namespace detail {
template <typename Derived>
std::string show_matrix(const Eigen::MatrixBase<Derived>& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += (j ? ", " : (i ? "; " : "")) + format_number(m(i, j));
  }
  return s + "]";
}

/// finite and symmetric, else an error; returns whether both hold
template <typename Derived>
bool check_finite_symmetric(ParamChecker& check, const std::string& field, const Eigen::MatrixBase<Derived>& m) {
  if (m.rows() != m.cols()) {
    check.fail(field, show_matrix(m), "must be a square matrix");
    return false;
  }
  if (!m.allFinite()) {
    check.fail(field, show_matrix(m), "must be a finite matrix");
    return false;
  }
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    check.fail(field, show_matrix(m), "must be symmetric");
    return false;
  }
  return true;
}
}  // namespace detail

/// Appends an error unless `m` is finite, symmetric (to 1e-12 relative) and positive definite.
template <typename Derived>
void check_spd(ParamChecker& check, const std::string& field, const Eigen::MatrixBase<Derived>& m) {
  if (!detail::check_finite_symmetric(check, field, m)) return;
  const Eigen::LLT<Eigen::MatrixXd> llt(m.eval());
  if (llt.info() != Eigen::Success) check.fail(field, detail::show_matrix(m), "must be positive definite");
}

/// Appends an error unless `m` is finite, symmetric (to 1e-12 relative) and positive
/// semi-definite: no eigenvalue below -1e-12 times the largest magnitude.
template <typename Derived>
void check_spsd(ParamChecker& check, const std::string& field, const Eigen::MatrixBase<Derived>& m) {
  if (!detail::check_finite_symmetric(check, field, m)) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(m), Eigen::EigenvaluesOnly);
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  if (eig.eigenvalues().minCoeff() < -1e-12 * scale) {
    check.fail(field, detail::show_matrix(m), "must be positive semi-definite");
  }
}

}  // namespace impctl
