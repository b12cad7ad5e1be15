#pragma once
// One step of a linear second-order system with its input held over the step.
//
//   xddot = Kx x + Kv xdot + Ku u,     z = [x; xdot]  (2n x 1),  u held constant over [t, t+h]
//   z(t+h) = Phi z(t) + Gamma u
//
// This is the integration step of an impedance model (Eqs. 4, 16-17 of the paper): the
// virtual trajectory and the measured force are held over the step. IM-IC predicts with it
// every control cycle, so Phi and Gamma are computed once, at configuration.

#include <Eigen/Core>
#include <optional>
#include <string_view>

namespace impctl {

enum class IntegrationScheme {
  kEuler,              ///< x' = x + h xdot,  xdot' = xdot + h xddot(x, xdot)          (the paper's Appendix)
  kSemiImplicitEuler,  ///< xdot' = xdot + h xddot(x, xdot),  x' = x + h xdot'        (symplectic Euler)
  kRk4,                ///< classical Runge-Kutta: Phi = sum_{k<=4} (hA)^k / k!
  kExact,              ///< zero-order-hold exact: [Phi Gamma; 0 I] = exp([A B; 0 0] h)
};

constexpr std::string_view scheme_key(IntegrationScheme s) {
  switch (s) {
    case IntegrationScheme::kEuler: return "euler";
    case IntegrationScheme::kSemiImplicitEuler: return "semi_implicit_euler";
    case IntegrationScheme::kRk4: return "rk4";
    case IntegrationScheme::kExact: return "exact";
  }
  return "?";
}

constexpr std::optional<IntegrationScheme> scheme_from_key(std::string_view key) {
  for (auto s : {IntegrationScheme::kEuler, IntegrationScheme::kSemiImplicitEuler, IntegrationScheme::kRk4,
                 IntegrationScheme::kExact}) {
    if (scheme_key(s) == key) return s;
  }
  return std::nullopt;
}

struct DiscreteStep {
  Eigen::MatrixXd phi;    ///< (2n x 2n) state transition
  Eigen::MatrixXd gamma;  ///< (2n x m) held-input gain
};

/// Phi and Gamma of one step of length h, for kx, kv (n x n) and ku (n x m); any n, m >= 1.
/// Not real-time safe (it allocates, and kExact takes a matrix exponential): call it at
/// configuration, not in update(). Throws std::invalid_argument on mismatched shapes.
/// One implementation at run-time sizes (src/numeric/discretize.cpp): the matrix exponential
/// is compiled once, not once per task size.
DiscreteStep discretize_second_order(const Eigen::MatrixXd& kx, const Eigen::MatrixXd& kv, const Eigen::MatrixXd& ku,
                                     double h, IntegrationScheme scheme);

}  // namespace impctl
