#pragma once
// The desired impedance (Eqs. 4 and 16), in task space:
//
//   M xddot = K (x_0 - x) + B (xdot_0 - xdot) - F_int          (F_int: on the environment)
//
// M, B, K are symmetric positive definite (N x N). ImpedanceModel also holds the one-step map
// of this model over a fixed step with x_0, xdot_0, F_int held (exact, RK4 or semi-implicit
// Euler, selectable), computed once at construction: PB-IC integrates its model with it every
// control period, IM-IC predicts its instantaneous model with it every cycle.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>

#include "impctl/numeric/discretize.hpp"
#include "impctl/numeric/matrix_checks.hpp"
#include "impctl/param_error.hpp"

namespace impctl {

template <int N>
struct ImpedanceParams {
  using Matrix = Eigen::Matrix<double, N, N>;
  Matrix mass = Matrix::Identity();       ///< M [kg]
  Matrix damping = Matrix::Identity();    ///< B [N s/m]
  Matrix stiffness = Matrix::Identity();  ///< K [N/m]

  ParamErrors validate(const std::string& prefix = "impedance.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check_spd<N>(check, prefix + "mass", mass);
    check_spd<N>(check, prefix + "damping", damping);
    check_spd<N>(check, prefix + "stiffness", stiffness);
    return errors;
  }
};

template <int N>
class ImpedanceModel {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  /// Precondition: params.validate() is empty and step > 0.
  ImpedanceModel(const ImpedanceParams<N>& params, double step, IntegrationScheme scheme)
      : params_(params), step_(step), scheme_(scheme) {
    mass_inverse_ = params.mass.llt().solve(Matrix::Identity());
    const Matrix kx = -mass_inverse_ * params.stiffness;
    const Matrix kv = -mass_inverse_ * params.damping;
    Eigen::Matrix<double, N, 3 * N> ku;
    ku << mass_inverse_ * params.stiffness, mass_inverse_ * params.damping, -mass_inverse_;
    map_ = discretize_second_order<N, 3 * N>(kx, kv, ku, step, scheme);
  }

  const ImpedanceParams<N>& params() const noexcept { return params_; }
  double step() const noexcept { return step_; }
  IntegrationScheme scheme() const noexcept { return scheme_; }

  /// xddot = M^-1 [K (x_0 - x) + B (xdot_0 - xdot) - F_int]. Real-time safe: yes.
  Vector acceleration(const Vector& x, const Vector& xdot, const Vector& x0, const Vector& xdot0,
                      const Vector& f_int) const noexcept {
    return mass_inverse_ * (params_.stiffness * (x0 - x) + params_.damping * (xdot0 - xdot) - f_int);
  }

  /// Advances (x, xdot) by one step with x_0, xdot_0, F_int held. Real-time safe: yes.
  void step(Vector& x, Vector& xdot, const Vector& x0, const Vector& xdot0, const Vector& f_int) const noexcept {
    Eigen::Matrix<double, 2 * N, 1> z;
    z << x, xdot;
    Eigen::Matrix<double, 3 * N, 1> u;
    u << x0, xdot0, f_int;
    const Eigen::Matrix<double, 2 * N, 1> next = map_.phi * z + map_.gamma * u;
    x = next.template head<N>();
    xdot = next.template tail<N>();
  }

 private:
  ImpedanceParams<N> params_;
  double step_;
  IntegrationScheme scheme_;
  Matrix mass_inverse_;
  DiscreteStep<N, 3 * N> map_;
};

}  // namespace impctl
