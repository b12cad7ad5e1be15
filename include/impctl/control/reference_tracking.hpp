#pragma once
// What PB-IC and IM-IC share: a task-space reference (x_d, xdot_d, xddot_d), taken to the joint
// space by Eq. 19 and tracked by an inner position loop (Eqs. 5, 20). The two differ only in
// where the reference comes from: PB-IC's model, or IM-IC's instantaneous model.

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

template <int Nq, int Nx>
class ReferenceTrackingController : public ImpedanceController<Nq, Nx> {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;
  using TaskVector = Eigen::Matrix<double, Nx, 1>;
  using JointVector = Eigen::Matrix<double, Nq, 1>;

 protected:
  /// All references must outlive the controller. `model` is the controller's belief about the robot.
  ReferenceTrackingController(const FixedRobotModel<Nq, Nx>& model, const ImpedanceModel<Nx>& impedance,
                              const VirtualTrajectory<Nx>& trajectory, const InnerLoop<Nq, Nx>& loop,
                              const JacobianDamping& jacobian_damping)
      : model_(model), impedance_(impedance), trajectory_(trajectory), loop_(loop), jacobian_damping_(jacobian_damping) {}

  /// Eq. 19 (IK seeded with `seed`), then the inner loop's torque. Real-time safe: yes.
  void track(const TaskVector& x_d, const TaskVector& xdot_d, const TaskVector& xddot_d, const JointVector& seed,
             const Input& in, Output& out) const noexcept {
    joint_reference<Nq, Nx>(model_, x_d, xdot_d, xddot_d, seed, jacobian_damping_, out);
    out.tau = loop_.torque(model_, in, out);
  }

  const FixedRobotModel<Nq, Nx>& model_;
  const ImpedanceModel<Nx>& impedance_;
  const VirtualTrajectory<Nx>& trajectory_;
  const InnerLoop<Nq, Nx>& loop_;
  JacobianDamping jacobian_damping_;
};

}  // namespace impctl
