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
#include <unsupported/Eigen/MatrixFunctions>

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

template <int N, int M>
struct DiscreteStep {
  Eigen::Matrix<double, 2 * N, 2 * N> phi;  ///< (2n x 2n) state transition
  Eigen::Matrix<double, 2 * N, M> gamma;    ///< (2n x m) held-input gain
};

/// Phi and Gamma of one step of length h. Not real-time safe for kExact (matrix exponential);
/// call it at configuration, not in update().
template <int N, int M>
DiscreteStep<N, M> discretize_second_order(const Eigen::Matrix<double, N, N>& kx,
                                           const Eigen::Matrix<double, N, N>& kv,
                                           const Eigen::Matrix<double, N, M>& ku, double h,
                                           IntegrationScheme scheme) {
  using StateMatrix = Eigen::Matrix<double, 2 * N, 2 * N>;
  using InputMatrix = Eigen::Matrix<double, 2 * N, M>;
  const auto identity = Eigen::Matrix<double, N, N>::Identity();

  // continuous-time form zdot = A z + B u
  StateMatrix a = StateMatrix::Zero();
  a.template topRightCorner<N, N>() = identity;
  a.template bottomLeftCorner<N, N>() = kx;
  a.template bottomRightCorner<N, N>() = kv;
  InputMatrix b = InputMatrix::Zero();
  b.template bottomRows<N>() = ku;

  DiscreteStep<N, M> step;
  switch (scheme) {
    case IntegrationScheme::kEuler: {
      step.phi = StateMatrix::Identity() + h * a;
      step.gamma = h * b;
      break;
    }
    case IntegrationScheme::kSemiImplicitEuler: {
      // velocity first: xdot' = xdot + h (kx x + kv xdot + ku u); then x' = x + h xdot'
      step.phi.template bottomLeftCorner<N, N>() = h * kx;
      step.phi.template bottomRightCorner<N, N>() = identity + h * kv;
      step.phi.template topLeftCorner<N, N>() = identity + h * h * kx;
      step.phi.template topRightCorner<N, N>() = h * (identity + h * kv);
      step.gamma.template bottomRows<N>() = h * ku;
      step.gamma.template topRows<N>() = h * h * ku;
      break;
    }
    case IntegrationScheme::kRk4: {
      // RK4 applied to a linear system with held input is its 4th-order Taylor polynomial
      const StateMatrix ha = h * a;
      const StateMatrix ha2 = ha * ha;
      const StateMatrix ha3 = ha2 * ha;
      step.phi = StateMatrix::Identity() + ha + ha2 / 2.0 + ha3 / 6.0 + ha3 * ha / 24.0;
      step.gamma = h * (StateMatrix::Identity() + ha / 2.0 + ha2 / 6.0 + ha3 / 24.0) * b;
      break;
    }
    case IntegrationScheme::kExact: {
      constexpr int kAug = 2 * N + M;
      Eigen::Matrix<double, kAug, kAug> augmented = Eigen::Matrix<double, kAug, kAug>::Zero();
      augmented.template topLeftCorner<2 * N, 2 * N>() = a * h;
      augmented.template topRightCorner<2 * N, M>() = b * h;
      const Eigen::Matrix<double, kAug, kAug> e = augmented.exp();
      step.phi = e.template topLeftCorner<2 * N, 2 * N>();
      step.gamma = e.template topRightCorner<2 * N, M>();
      break;
    }
  }
  return step;
}

}  // namespace impctl
