#pragma once
// PB-IC, position-based impedance control (inner/outer, admittance; the paper's Eqs. 4-5):
//
//   M xddot_m = K (x_0 - x_m) + B (xdot_0 - xdot_m) - F_int       the model, driven by the
//                                                                 measured force only
//   (q_d, qdot_d, qddot_d) from (x_m, xdot_m, xddot_m)            Eq. 19
//   tau = J^T F_int + h + H [qddot_d + D (qdot_d - qdot) + P (q_d - q)]   Eq. 5
//
// The model starts at the robot's state on reset() and then evolves independently of the
// robot's actual position: when the robot is pushed off it, the inner loop's own impedance
// (P, D) decides how it returns (Sec. 2.2.3). The model advances one control period per update,
// with the force measured in that cycle held.

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

template <int Nq, int Nx>
class PositionBasedController final : public ImpedanceController<Nq, Nx> {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;

  /// `impedance.step()` is the control period: the model advances by it each update.
  PositionBasedController(const RobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& impedance,
                          const VirtualTrajectory<Nx>& trajectory, const InnerLoop<Nq, Nx>& loop,
                          double jacobian_damping = 1e-6)
      : model_(model), impedance_(impedance), trajectory_(trajectory), loop_(loop), jacobian_damping_(jacobian_damping) {}

  Method method() const noexcept override { return Method::kPositionBased; }

  void reset(const Input& in) noexcept override {
    x_m_ = model_.forward_kinematics(in.q);
    xdot_m_ = model_.jacobian(in.q) * in.qdot;
    q_d_ = in.q;
  }

  void update(const Input& in, Output& out) noexcept override {
    Eigen::Matrix<double, Nx, 1> x0, xdot0;
    trajectory_.sample(in.t, x0, xdot0);
    // the model's acceleration at its current state (Eq. 4)
    const Eigen::Matrix<double, Nx, 1> xddot_m = impedance_.acceleration(x_m_, xdot_m_, x0, xdot0, in.f_int);
    joint_reference<Nq, Nx>(model_, x_m_, xdot_m_, xddot_m, q_d_, jacobian_damping_, out);
    q_d_ = out.q_d;
    out.tau = loop_.torque(model_, in, out);
    // advance the model to the next control instant, force held
    impedance_.step(x_m_, xdot_m_, x0, xdot0, in.f_int);
  }

  const Eigen::Matrix<double, Nx, 1>& model_position() const noexcept { return x_m_; }

 private:
  const RobotModel<Nq, Nx>& model_;
  const ImpedanceModel<Nx>& impedance_;
  const VirtualTrajectory<Nx>& trajectory_;
  const InnerLoop<Nq, Nx>& loop_;
  double jacobian_damping_;
  Eigen::Matrix<double, Nx, 1> x_m_ = Eigen::Matrix<double, Nx, 1>::Zero();
  Eigen::Matrix<double, Nx, 1> xdot_m_ = Eigen::Matrix<double, Nx, 1>::Zero();
  Eigen::Matrix<double, Nq, 1> q_d_ = Eigen::Matrix<double, Nq, 1>::Zero();
};

}  // namespace impctl
