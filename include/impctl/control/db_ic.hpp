#pragma once
// DB-IC, dynamics-based impedance control (Hogan; the paper's Eq. 3):
//
//   xddot* = M^-1 {K [x_0 - L(q)] + B (xdot_0 - J qdot) - F_int}
//   tau    = J^T F_int + h(q, qdot) + H(q) J^-1 (xddot* - Jdot qdot)
//
// With the estimated model exact, the end effector obeys the desired impedance.

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

template <int Nq, int Nx>
class DynamicsBasedController final : public ImpedanceController<Nq, Nx> {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;

  /// `model` is the controller's belief about the robot (not the plant); all references must
  /// outlive the controller.
  DynamicsBasedController(const FixedRobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& impedance,
                          const VirtualTrajectory<Nx>& trajectory, const JacobianDamping& jacobian_damping = {})
      : model_(model), impedance_(impedance), trajectory_(trajectory), jacobian_damping_(jacobian_damping) {}

  Method method() const noexcept override { return Method::kDynamicsBased; }
  void reset(const Input&) noexcept override {}

  void update(const Input& in, Output& out) noexcept override {
    Eigen::Matrix<double, Nx, 1> x0, xdot0;
    trajectory_.sample(in.t, x0, xdot0);
    const Eigen::Matrix<double, Nx, Nq> j = model_.jacobian(in.q);
    const Eigen::Matrix<double, Nx, 1> x = model_.forward_kinematics(in.q);
    const Eigen::Matrix<double, Nx, 1> xdot = j * in.qdot;
    // xddot* = M^-1 {K [x_0 - L(q)] + B (xdot_0 - J qdot) - F_int}
    const Eigen::Matrix<double, Nx, 1> xddot = impedance_.acceleration(x, xdot, x0, xdot0, in.f_int);
    // qddot = J^-1 (xddot* - Jdot qdot), damped near singular poses (damped_inverse.hpp)
    const DampedInverse<Nq, Nx> j_inv(j, jacobian_damping_);
    const Eigen::Matrix<double, Nq, 1> qddot = j_inv.solve(xddot - model_.jacobian_dot_qdot(in.q, in.qdot));
    out.jacobian = j_inv.conditioning();
    // tau = J^T F_int + h + H qddot
    out.tau = j.transpose() * in.f_int + model_.bias(in.q, in.qdot) + model_.inertia(in.q) * qddot;
    out.has_reference = false;
    out.ik_status = IkStatus::kOk;
  }

 private:
  const FixedRobotModel<Nq, Nx>& model_;
  const ImpedanceModel<Nx>& impedance_;
  const VirtualTrajectory<Nx>& trajectory_;
  JacobianDamping jacobian_damping_;
};

}  // namespace impctl
