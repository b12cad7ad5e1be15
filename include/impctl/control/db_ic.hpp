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
                          const NullSpaceParams& null_space = {});

  Method method() const noexcept override { return Method::kDynamicsBased; }
  const RobotModel& model() const noexcept override { return model_; }
  const TaskAxes& task_axes() const noexcept override { return axes_; }

 private:
  void do_reset(const ControllerInput&, ControllerData&) const noexcept override {}
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override;

  const RobotModel& model_;
  TaskAxes axes_;
  const ImpedanceModel& impedance_;
  const VirtualTrajectory& trajectory_;
  JacobianDamping jacobian_damping_;
  NullSpaceParams null_space_;
};

}  // namespace impctl
