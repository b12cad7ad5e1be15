#pragma once
// IM-IC, instantaneous-model impedance control (the paper's Eqs. 16-20):
//
//   x_im(t) = L(q), xdot_im(t) = J qdot                        re-initialised at the robot
//   (x_im, xdot_im)(t + Delta t): Eq. 16 integrated over Delta t with x_0, xdot_0, F_int held (Eq. 17)
//   xddot_im(t + Delta t) = M^-1 {K [x_0 - x_im] + B [xdot_0 - xdot_im] - F_int}   (Eq. 18)
//   (q_d, qdot_d, qddot_d) from the prediction                 (Eq. 19)
//   tau = J^T F_int + h + H [qddot_d + D (qdot_d - qdot) + P (q_d - q)]   (Eq. 20)
//
// The prediction uses the ImpedanceModel's one-step map, whose step is Delta t (the control
// period by default). As Delta t -> 0 IM-IC tends to DB-IC (Sec. 4.2).

#include "impctl/control/reference_tracking.hpp"

namespace impctl {

template <int Nq, int Nx>
class InstantaneousModelController final : public ReferenceTrackingController<Nq, Nx> {
  using Base = ReferenceTrackingController<Nq, Nx>;

 public:
  using typename Base::Input;
  using typename Base::Output;

  /// `instantaneous_model.step()` is Delta t.
  InstantaneousModelController(const FixedRobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& instantaneous_model,
                               const VirtualTrajectory<Nx>& trajectory, const InnerLoop<Nq, Nx>& loop,
                               const JacobianDamping& jacobian_damping = {})
      : Base(model, instantaneous_model, trajectory, loop, jacobian_damping) {}

  Method method() const noexcept override { return Method::kInstantaneousModel; }
  void reset(const Input&) noexcept override {}

  void update(const Input& in, Output& out) noexcept override {
    Eigen::Matrix<double, Nx, 1> x0, xdot0;
    this->trajectory_.sample(in.t, x0, xdot0);
    // the instantaneous model starts at the measured state
    Eigen::Matrix<double, Nx, 1> x_im = this->model_.forward_kinematics(in.q);
    Eigen::Matrix<double, Nx, 1> xdot_im = this->model_.jacobian(in.q) * in.qdot;
    // predict one step ahead (Eq. 17), then its acceleration there (Eq. 18)
    this->impedance_.step(x_im, xdot_im, x0, xdot0, in.f_int);
    const Eigen::Matrix<double, Nx, 1> xddot_im = this->impedance_.acceleration(x_im, xdot_im, x0, xdot0, in.f_int);
    // Eq. 19 and the inner loop (Eq. 20), the IK seeded at the measured configuration
    this->track(x_im, xdot_im, xddot_im, in.q, in, out);
  }
};

}  // namespace impctl
