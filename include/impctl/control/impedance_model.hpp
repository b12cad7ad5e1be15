#pragma once
// The desired impedance (Eqs. 4 and 16), in task space:
//
//   M xddot = K (x_0 - x) + B (xdot_0 - xdot) - F_int          (F_int: on the environment)
//
// M, B, K are symmetric positive definite (m x m, m the task's size, 1 to 6). ImpedanceModel
// also holds the one-step map of this model over a fixed step with x_0, xdot_0, F_int held
// (exact, RK4 or semi-implicit Euler, selectable), computed once at construction: PB-IC
// integrates its model with it every control period, IM-IC predicts its instantaneous model with
// it every cycle.

#include <Eigen/Core>
#include <string>

#include "impctl/numeric/discretize.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct ImpedanceParams {
  TaskMatrix mass;       ///< M [kg] (m x m)
  TaskMatrix damping;    ///< B [N s/m]
  TaskMatrix stiffness;  ///< K [N/m]

  /// M = B = K = I, m x m (1 <= m <= 6)
  static ImpedanceParams identity(int m);

  /// each of M, B, K m x m, symmetric positive definite; every problem names prefix + field
  ParamErrors validate(const std::string& prefix, int task_size) const;
  int size() const noexcept { return static_cast<int>(mass.rows()); }
};

class ImpedanceModel {
 public:
  /// Precondition: params.validate(...) is empty and step > 0.
  ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme);

  const ImpedanceParams& params() const noexcept { return params_; }
  double step() const noexcept { return step_; }
  IntegrationScheme scheme() const noexcept { return scheme_; }
  int size() const noexcept { return params_.size(); }

  /// xddot = M^-1 [K (x_0 - x) + B (xdot_0 - xdot) - F_int]. Real-time safe: yes.
  TaskVector acceleration(const TaskVector& x, const TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
                          const TaskVector& f_int) const noexcept {
    return mass_inverse_ * (params_.stiffness * (x0 - x) + params_.damping * (xdot0 - xdot) - f_int);
  }

  /// Advances (x, xdot) by one step with x_0, xdot_0, F_int held:
  ///   [x; xdot] <- Phi [x; xdot] + Gamma [x_0; xdot_0; F_int].  Real-time safe: yes.
  void step(TaskVector& x, TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
            const TaskVector& f_int) const noexcept;

 private:
  using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 12, 1>;
  using InputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 18, 1>;
  ImpedanceParams params_;
  double step_;
  IntegrationScheme scheme_;
  TaskMatrix mass_inverse_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 12, 12> phi_;    ///< 2m x 2m
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 12, 18> gamma_;  ///< 2m x 3m
};

}  // namespace impctl
