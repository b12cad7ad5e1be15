#pragma once
// DB-IC, dynamics-based impedance control (Hogan; the paper's Eq. 3):
//
//   xddot* = M^-1 {K [x_0 - L(q)] + B (xdot_0 - J qdot) - F_int}
//   tau    = J^T F_int + h(q, qdot) + H(q) J^-1 (xddot* - Jdot qdot)
//
// With the estimated model exact, the end effector obeys the desired impedance. Every term at
// the measured state comes from one RobotModel::compute per cycle. On an arm with more joints
// than task coordinates, an optional posture impedance acts in the null space
// (null_space.hpp):  tau += N^T [K_ns (q_ns - q) - D_ns qdot].

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/null_space.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

class DynamicsBasedController final : public ImpedanceController {
 public:
  /// `model` is the controller's belief about the robot (not the plant); `axes` the task, of
  /// impedance.size() translational coordinates. All references must outlive the controller.
  /// Precondition: null_space.validate(...) is empty.
  DynamicsBasedController(const RobotModel& model, const TaskAxes& axes, const ImpedanceModel& impedance,
                          const VirtualTrajectory& trajectory, const JacobianDamping& jacobian_damping = {},
                          const NullSpaceParams& null_space = {})
      : model_(model), axes_(axes), impedance_(impedance), trajectory_(trajectory), jacobian_damping_(jacobian_damping),
        null_space_(null_space) {
    check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
    if (const ParamErrors e = null_space.validate("null_space.", model.joint_count()); !e.empty()) {
      throw std::invalid_argument("DynamicsBasedController: " + e.front().message());
    }
  }

  Method method() const noexcept override { return Method::kDynamicsBased; }
  const RobotModel& model() const noexcept override { return model_; }
  const TaskAxes& task_axes() const noexcept override { return axes_; }
  void reset(const ControllerInput&, ControllerData&) const noexcept override {}

  void update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override {
    TaskVector x0, xdot0;
    trajectory_.sample(in.t, x0, xdot0);
    RobotData& r = data.robot;
    model_.compute(in.q, in.qdot, r);
    const TaskJacobian j = axes_.select_rows(r.J_WE);
    const TaskVector x = axes_.select_position(r.X_WE.translation());
    const TaskVector xdot = axes_.select(r.V_WE);
    // xddot* = M^-1 {K [x_0 - L(q)] + B (xdot_0 - J qdot) - F_int}
    const TaskVector xddot = impedance_.acceleration(x, xdot, x0, xdot0, in.F_int_W);
    // qddot = J^-1 (xddot* - Jdot qdot), damped near singular poses (damped_inverse.hpp)
    const DampedInverse j_inv(j, jacobian_damping_);
    const JointVector qddot = j_inv.solve(xddot - axes_.select(r.Jdot_qdot_WE));
    out.jacobian = j_inv.conditioning();
    // tau = J^T F_int + h + H qddot
    out.tau = j.transpose() * in.F_int_W + r.h + r.H * qddot;
    // + N^T [K_ns (q_ns - q) - D_ns qdot], the posture out of the task's way
    if (null_space_.enabled) {
      out.tau += null_space_projection(null_space_.projector, r, j, posture_torque(null_space_, in.q, in.qdot),
                                       out.jacobian.damping, jacobian_damping_);
    }
    out.has_reference = false;
    out.ik_status = IkStatus::kOk;
  }

 private:
  const RobotModel& model_;
  TaskAxes axes_;
  const ImpedanceModel& impedance_;
  const VirtualTrajectory& trajectory_;
  JacobianDamping jacobian_damping_;
  NullSpaceParams null_space_;
};

}  // namespace impctl
