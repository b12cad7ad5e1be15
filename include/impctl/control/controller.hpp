#pragma once
// One interface for the three impedance controllers (DB-IC, PB-IC, IM-IC), and the inner
// position loop that PB-IC and IM-IC share.
//
// The caller measures q, qdot and F_int (the force the end effector exerts on the environment),
// passes the time, and gets the joint torque; PB-IC and IM-IC also give their joint reference
// (q_d, qdot_d, qddot_d of Eq. 19), which a position-controlled robot takes instead of torque.
//
// Real-time path: update() allocates nothing, throws nothing, prints nothing, reads no clock.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>

#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/guard_fault.hpp"
#include "impctl/method.hpp"
#include "impctl/numeric/matrix_checks.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/fixed_robot_model.hpp"

namespace impctl {

template <int Nq, int Nx>
struct ControllerInput {
  Eigen::Matrix<double, Nq, 1> q = Eigen::Matrix<double, Nq, 1>::Zero();     ///< measured [rad]
  Eigen::Matrix<double, Nq, 1> qdot = Eigen::Matrix<double, Nq, 1>::Zero();  ///< measured [rad/s]
  Eigen::Matrix<double, Nx, 1> f_int = Eigen::Matrix<double, Nx, 1>::Zero(); ///< on the environment [N]
  double t = 0.0;                                                            ///< [s]
  double measurement_age = 0.0;  ///< how old q, qdot, F_int are at t [s], as the caller's driver knows it
};

template <int Nq, int Nx>
struct ControllerOutput {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, Nq, 1> tau = Eigen::Matrix<double, Nq, 1>::Zero();  ///< joint torque [N m]
  bool has_reference = false;  ///< PB-IC, IM-IC: the fields below are the joint reference
  Eigen::Matrix<double, Nq, 1> q_d = Eigen::Matrix<double, Nq, 1>::Constant(kNaN);
  Eigen::Matrix<double, Nq, 1> qdot_d = Eigen::Matrix<double, Nq, 1>::Constant(kNaN);
  Eigen::Matrix<double, Nq, 1> qddot_d = Eigen::Matrix<double, Nq, 1>::Constant(kNaN);
  /// task-space reference: PB-IC's model state x_m, IM-IC's prediction x_im(t + Delta t); for
  /// DB-IC the commanded end-effector acceleration's target is not a position, so NaN
  Eigen::Matrix<double, Nx, 1> x_d = Eigen::Matrix<double, Nx, 1>::Constant(kNaN);
  Eigen::Matrix<double, Nx, 1> xdot_d = Eigen::Matrix<double, Nx, 1>::Constant(kNaN);
  IkStatus ik_status = IkStatus::kOk;
  JacobianConditioning jacobian;  ///< of the Jacobian the task-to-joint map inverted this cycle
  GuardDiagnostics guard;  ///< filled by GuardedController; default for a bare controller
};

template <int Nq, int Nx>
class ImpedanceController {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;
  virtual ~ImpedanceController() = default;
  virtual Method method() const noexcept = 0;
  /// Activation at the measured state: internal models start where the robot is, so that
  /// nothing jumps. Real-time safe: yes.
  virtual void reset(const Input& in) noexcept = 0;
  /// One control cycle. Real-time safe: yes.
  virtual void update(const Input& in, Output& out) noexcept = 0;
};

/// The inner position loop of Eqs. 5 and 20, PD with dynamic compensation:
///   tau = J^T F_int + h(q, qdot) + H(q) [a qddot_d + D (qdot_d - qdot) + P (q_d - q)]
/// with a = 1 (the paper) or a = 0 (no acceleration feed-forward, as an industrial servo).
/// +J^T F_int cancels the contact force under impctl's sign convention (docs/notation.md).
template <int Nq>
struct InnerLoopParams {
  using Matrix = Eigen::Matrix<double, Nq, Nq>;
  Matrix p_gain = Matrix::Zero();  ///< P [1/s^2], joint space, per unit inertia
  Matrix d_gain = Matrix::Zero();  ///< D [1/s]
  bool acceleration_feedforward = true;

  /// P and D symmetric and positive semi-definite: a negative direction would push the joint
  /// away from its reference.
  ParamErrors validate(const std::string& prefix) const {
    ParamErrors errors;
    ParamChecker check(errors);
    check_spsd<Nq>(check, prefix + "p_gain", p_gain);
    check_spsd<Nq>(check, prefix + "d_gain", d_gain);
    return errors;
  }
};

/// The inner position loop of PB-IC and IM-IC: from the joint reference (q_d, qdot_d, qddot_d
/// in `ref`) and the measurement to a torque. Replaceable: a user's own position controller
/// implements this. Real-time safe: torque() must be.
template <int Nq, int Nx>
class InnerLoop {
 public:
  virtual ~InnerLoop() = default;
  virtual Eigen::Matrix<double, Nq, 1> torque(const FixedRobotModel<Nq, Nx>& model, const ControllerInput<Nq, Nx>& in,
                                              const ControllerOutput<Nq, Nx>& ref) const noexcept = 0;
};

/// PD with dynamic compensation (Eqs. 5 and 20), with or without the acceleration feed-forward.
template <int Nq, int Nx>
class PdInverseDynamicsLoop final : public InnerLoop<Nq, Nx> {
 public:
  explicit PdInverseDynamicsLoop(const InnerLoopParams<Nq>& p) : p_(p) {}
  const InnerLoopParams<Nq>& params() const noexcept { return p_; }

  Eigen::Matrix<double, Nq, 1> torque(const FixedRobotModel<Nq, Nx>& model, const ControllerInput<Nq, Nx>& in,
                                      const ControllerOutput<Nq, Nx>& ref) const noexcept override {
    const double a = p_.acceleration_feedforward ? 1.0 : 0.0;
    // tau = J^T F_int + h(q, qdot) + H(q) [a qddot_d + D (qdot_d - qdot) + P (q_d - q)]
    const Eigen::Matrix<double, Nq, 1> command =
        a * ref.qddot_d + p_.d_gain * (ref.qdot_d - in.qdot) + p_.p_gain * (ref.q_d - in.q);
    return model.jacobian(in.q).transpose() * in.f_int + model.bias(in.q, in.qdot) + model.inertia(in.q) * command;
  }

 private:
  InnerLoopParams<Nq> p_;
};

}  // namespace impctl

namespace impctl {

/// Eq. 19: a task-space reference to the joint space, at the desired configuration:
///   q_d = L^-1(x_d) (near `seed`),  qdot_d = J(q_d)^-1 xdot_d,  qddot_d = J(q_d)^-1 [xddot_d - Jdot(q_d, qdot_d) qdot_d]
/// Writes q_d, qdot_d, qddot_d, x_d, xdot_d and ik_status into `out`. Real-time safe: yes.
template <int Nq, int Nx>
void joint_reference(const FixedRobotModel<Nq, Nx>& model, const Eigen::Matrix<double, Nx, 1>& x_d,
                     const Eigen::Matrix<double, Nx, 1>& xdot_d, const Eigen::Matrix<double, Nx, 1>& xddot_d,
                     const Eigen::Matrix<double, Nq, 1>& seed, const JacobianDamping& jacobian_damping,
                     ControllerOutput<Nq, Nx>& out) noexcept {
  const IkResult<Nq> ik = model.inverse_kinematics(x_d, seed);
  out.ik_status = ik.status;
  out.q_d = ik.q;
  const DampedInverse<Nq, Nx> j_inv(model.jacobian(out.q_d), jacobian_damping);
  out.jacobian = j_inv.conditioning();
  out.qdot_d = j_inv.solve(xdot_d);
  out.qddot_d = j_inv.solve(xddot_d - model.jacobian_dot_qdot(out.q_d, out.qdot_d));
  out.x_d = x_d;
  out.xdot_d = xdot_d;
  out.has_reference = true;
}

}  // namespace impctl
