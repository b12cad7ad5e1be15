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
//
// On SE(3) (a task with rx, ry, rz; task_axes.hpp) x_0 - x is the pose error x_0 (-) x =
// [p_0 - p; log(R_0 R^T)] in W, xdot = [v; w] and xddot = [dv/dt; dw/dt]:
//
//   M [dv/dt; dw/dt] = K (x_0 (-) x) + B (xdot_0 - xdot) - F_int,   F_int = [force; moment] at E
//
// (the angle/axis impedance of Caccavale, Natale, Siciliano & Villani, 1999: the rotational
// spring's torque is K_r times the rotation vector, bounded by |K_r| pi). A step is taken in the
// tangent space at the current pose (the chart x (+) z, z = 0 at the step's start): the linear
// map above advances z with the error x_0 (-) x held in it, then x <- x (+) z. The pose stays on
// SO(3) exactly; in the chart d/dt z = xdot to first order in the step's rotation.
//
// The compliance frame C: M, B, K are given in C, a frame fixed in W with rotation R_WC, and act
// in W as T M T^T, T B T^T, T K T^T with T = diag(R_WC, R_WC) (the translational and rotational
// blocks alike). R_WC = I, the default, is the base frame.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "impctl/numeric/discretize.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct ImpedanceParams {
  TaskMatrix mass;       ///< M [kg] (m x m)
  TaskMatrix damping;    ///< B [N s/m]
  TaskMatrix stiffness;  ///< K [N/m]; rotational rows and columns in N m/rad (M: kg m^2, B: N m s/rad)
  /// R_WC, the compliance frame's rotation in W (above); identity: the base frame
  Eigen::Matrix3d compliance_rotation = Eigen::Matrix3d::Identity();

  /// M = B = K = I, m x m (1 <= m <= 6)
  static ImpedanceParams identity(int m);

  /// each of M, B, K m x m, symmetric positive definite; every problem names prefix + field
  ParamErrors validate(const std::string& prefix, int task_size) const;
  /// as above for the task `axes`, and compliance_rotation a rotation, other than the identity
  /// only where the task has x, y and z
  ParamErrors validate(const std::string& prefix, const TaskAxes& axes) const;
  int size() const noexcept { return static_cast<int>(mass.rows()); }
};

class ImpedanceModel {
 public:
  /// Precondition: params.validate(prefix, axes) is empty and step > 0 (else
  /// std::invalid_argument).
  ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme, const TaskAxes& axes);
  /// For Euclidean coordinates (a translational task, the 1-D analysis' axis): no orientation,
  /// no compliance frame.
  ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme);

  /// as given (in the compliance frame)
  const ImpedanceParams& params() const noexcept { return params_; }
  /// M, B, K acting in W (the compliance frame's rotation applied)
  const TaskMatrix& mass_W() const noexcept { return mass_W_; }
  const TaskMatrix& damping_W() const noexcept { return damping_W_; }
  const TaskMatrix& stiffness_W() const noexcept { return stiffness_W_; }
  /// the task it was made for; nullopt: Euclidean coordinates
  const std::optional<TaskAxes>& axes() const noexcept { return axes_; }
  /// the model's pose coordinates are on SE(3) (a task with rx, ry, rz), not Euclidean
  bool on_se3() const noexcept { return axes_.has_value() && axes_->has_orientation(); }
  /// x_0 (-) x (task_axes.hpp); x_0 - x for Euclidean coordinates
  TaskVector error(const TaskVector& x0, const TaskVector& x) const noexcept {
    return on_se3() ? axes_->difference(x0, x) : TaskVector(x0 - x);
  }
  double step() const noexcept { return step_; }
  IntegrationScheme scheme() const noexcept { return scheme_; }
  int size() const noexcept { return params_.size(); }

  /// xddot = M^-1 [K (x_0 (-) x) + B (xdot_0 - xdot) - F_int]. Real-time safe: yes.
  TaskVector acceleration(const TaskVector& x, const TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
                          const TaskVector& f_int) const noexcept {
    return mass_inverse_ * (stiffness_W_ * error(x0, x) + damping_W_ * (xdot0 - xdot) - f_int);
  }

  /// Advances (x, xdot) by one step with x_0, xdot_0, F_int held:
  ///   [x; xdot] <- Phi [x; xdot] + Gamma [x_0; xdot_0; F_int]           (Euclidean)
  ///   [z; xdot] <- Phi [0; xdot] + Gamma [x_0 (-) x; xdot_0; F_int], x <- x (+) z   (SE(3))
  /// Real-time safe: yes.
  void step(TaskVector& x, TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
            const TaskVector& f_int) const noexcept;

 private:
  ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme, std::optional<TaskAxes> axes);
  using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 12, 1>;
  using InputVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 18, 1>;
  ImpedanceParams params_;
  double step_;
  IntegrationScheme scheme_;
  std::optional<TaskAxes> axes_;  ///< nullopt: Euclidean
  TaskMatrix mass_W_, damping_W_, stiffness_W_;
  TaskMatrix mass_inverse_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 12, 12> phi_;    ///< 2m x 2m
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 12, 18> gamma_;  ///< 2m x 3m
};

}  // namespace impctl
