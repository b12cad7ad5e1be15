#pragma once
// Legal but likely unstable in discrete time: a mode whose natural frequency omega times the step
// h that samples or integrates it is large. Below omega h = 0.5 a period has at least
// 4 pi ~ 12.6 samples; above it the zero-order hold's half-step delay (phase omega h / 2) and an
// explicit integrator's growth (explicit Euler is unstable at any omega h for an undamped mode,
// and fast at omega h > 0.5) erode the continuous-time margins that the 1-D analysis computes.
// The loaders accept such values and return these warnings; the CLI prints them to stderr and
// the Python package raises them as warnings.

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "impctl/param_error.hpp"

namespace impctl {

inline constexpr double kMaxOmegaStep = 0.5;

/// The largest natural frequency of M xddot + K x = 0, sqrt(lambda_max(M^-1 K)) [rad/s];
/// NaN when M is not positive definite or K not symmetric positive semi-definite.
template <int N>
double max_natural_frequency(const Eigen::Matrix<double, N, N>& mass, const Eigen::Matrix<double, N, N>& stiffness) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> solver(stiffness, mass);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  const double lambda = solver.eigenvalues().maxCoeff();
  return lambda >= 0.0 ? std::sqrt(lambda) : std::numeric_limits<double>::quiet_NaN();
}

/// Adds a warning on `field` when omega * step > kMaxOmegaStep.
inline void warn_omega_step(ParamErrors& warnings, const std::string& field, double field_value, double omega,
                            double step, const std::string& what, const std::string& step_name) {
  if (!(std::isfinite(omega) && omega * step > kMaxOmegaStep)) return;
  const auto short_number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g", v);
    return std::string(text);
  };
  warnings.push_back({field, format_number(field_value),
                      "likely unstable in discrete time: " + what + " has omega = " + short_number(omega) +
                          " rad/s, and omega * " + step_name + " = " + short_number(omega * step) + " > " +
                          short_number(kMaxOmegaStep) + " (accepted)"});
}

}  // namespace impctl
