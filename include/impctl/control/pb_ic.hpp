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

#include "impctl/control/reference_tracking.hpp"

namespace impctl {

template <int Nq, int Nx>
class PositionBasedController final : public ReferenceTrackingController<Nq, Nx> {
  using Base = ReferenceTrackingController<Nq, Nx>;

 public:
  using typename Base::Input;
  using typename Base::Output;

  /// `impedance.step()` is the control period: the model advances by it each update.
  PositionBasedController(const FixedRobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& impedance,
                          const VirtualTrajectory<Nx>& trajectory, const InnerLoop<Nq, Nx>& loop,
                          const JacobianDamping& jacobian_damping = {})
      : Base(model, impedance, trajectory, loop, jacobian_damping) {}

  Method method() const noexcept override { return Method::kPositionBased; }

  void reset(const Input& in) noexcept override {
    x_m_ = this->model_.forward_kinematics(in.q);
    xdot_m_ = this->model_.jacobian(in.q) * in.qdot;
    q_d_ = in.q;
  }

  void update(const Input& in, Output& out) noexcept override {
    Eigen::Matrix<double, Nx, 1> x0, xdot0;
    this->trajectory_.sample(in.t, x0, xdot0);
    // the model's acceleration at its current state (Eq. 4), then Eq. 19 and the inner loop
    const Eigen::Matrix<double, Nx, 1> xddot_m = this->impedance_.acceleration(x_m_, xdot_m_, x0, xdot0, in.f_int);
    this->track(x_m_, xdot_m_, xddot_m, q_d_, in, out);
    q_d_ = out.q_d;
    // advance the model to the next control instant, force held
    this->impedance_.step(x_m_, xdot_m_, x0, xdot0, in.f_int);
  }

  const Eigen::Matrix<double, Nx, 1>& model_position() const noexcept { return x_m_; }

 private:
  Eigen::Matrix<double, Nx, 1> x_m_ = Eigen::Matrix<double, Nx, 1>::Zero();
  Eigen::Matrix<double, Nx, 1> xdot_m_ = Eigen::Matrix<double, Nx, 1>::Zero();
  Eigen::Matrix<double, Nq, 1> q_d_ = Eigen::Matrix<double, Nq, 1>::Zero();
};

}  // namespace impctl
