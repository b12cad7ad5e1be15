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

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

template <int Nq, int Nx>
class InstantaneousModelController final : public ImpedanceController<Nq, Nx> {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;

  /// `instantaneous_model.step()` is Delta t.
  InstantaneousModelController(const RobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& instantaneous_model,
                               const VirtualTrajectory<Nx>& trajectory, const InnerLoop<Nq, Nx>& loop,
                               double jacobian_damping = 1e-6)
      : model_(model), impedance_(instantaneous_model), trajectory_(trajectory), loop_(loop),
        jacobian_damping_(jacobian_damping) {}

  Method method() const noexcept override { return Method::kInstantaneousModel; }
  void reset(const Input&) noexcept override {}

  void update(const Input& in, Output& out) noexcept override {
    Eigen::Matrix<double, Nx, 1> x0, xdot0;
    trajectory_.sample(in.t, x0, xdot0);
    // the instantaneous model starts at the measured state
    Eigen::Matrix<double, Nx, 1> x_im = model_.forward_kinematics(in.q);
    Eigen::Matrix<double, Nx, 1> xdot_im = model_.jacobian(in.q) * in.qdot;
    // predict one step ahead (Eq. 17), then its acceleration there (Eq. 18)
    impedance_.step(x_im, xdot_im, x0, xdot0, in.f_int);
    const Eigen::Matrix<double, Nx, 1> xddot_im = impedance_.acceleration(x_im, xdot_im, x0, xdot0, in.f_int);
    joint_reference<Nq, Nx>(model_, x_im, xdot_im, xddot_im, in.q, jacobian_damping_, out);
    out.tau = loop_.torque(model_, in, out);
  }

 private:
  const RobotModel<Nq, Nx>& model_;
  const ImpedanceModel<Nx>& impedance_;
  const VirtualTrajectory<Nx>& trajectory_;
  const InnerLoop<Nq, Nx>& loop_;
  double jacobian_damping_;
};

}  // namespace impctl
