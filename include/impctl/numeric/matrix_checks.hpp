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
template <int N>
std::string show_matrix(const Eigen::Matrix<double, N, N>& m) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) s += (j ? ", " : (i ? "; " : "")) + format_number(m(i, j));
  }
  return s + "]";
}

/// finite and symmetric, else an error; returns whether both hold
template <int N>
bool check_finite_symmetric(ParamChecker& check, const std::string& field, const Eigen::Matrix<double, N, N>& m) {
  if (!m.allFinite()) {
    check.fail(field, show_matrix<N>(m), "must be a finite matrix");
    return false;
  }
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    check.fail(field, show_matrix<N>(m), "must be symmetric");
    return false;
  }
  return true;
}
}  // namespace detail

/// Appends an error unless `m` is finite, symmetric (to 1e-12 relative) and positive definite.
template <int N>
void check_spd(ParamChecker& check, const std::string& field, const Eigen::Matrix<double, N, N>& m) {
  if (!detail::check_finite_symmetric<N>(check, field, m)) return;
  Eigen::LLT<Eigen::Matrix<double, N, N>> llt(m);
  if (llt.info() != Eigen::Success) check.fail(field, detail::show_matrix<N>(m), "must be positive definite");
}

/// Appends an error unless `m` is finite, symmetric (to 1e-12 relative) and positive
/// semi-definite: no eigenvalue below -1e-12 times the largest magnitude.
template <int N>
void check_spsd(ParamChecker& check, const std::string& field, const Eigen::Matrix<double, N, N>& m) {
  if (!detail::check_finite_symmetric<N>(check, field, m)) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(m, Eigen::EigenvaluesOnly);
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  if (eig.eigenvalues().minCoeff() < -1e-12 * scale) {
    check.fail(field, detail::show_matrix<N>(m), "must be positive semi-definite");
  }
}

}  // namespace impctl
