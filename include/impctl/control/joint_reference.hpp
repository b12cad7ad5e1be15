#pragma once
// Eq. 19: a task-space reference to the joint space, at the desired configuration:
//
//   q_d = L^-1(x_d) (near `seed`, by `ik`: inverse_kinematics.hpp),  qdot_d = J(q_d)^-1 xdot_d,
//   qddot_d = J(q_d)^-1 [xddot_d - Jdot(q_d, qdot_d) qdot_d]
//
// J^-1 damped near singular poses (damped_inverse.hpp).

#include "impctl/control/controller_io.hpp"
#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/robot_model.hpp"

namespace impctl {

/// Writes q_d, qdot_d, qddot_d, x_d, xdot_d, ik_status, jacobian and has_reference into `out`;
/// `at_reference` (the model's data) is left at (q_d, qdot_d). Real-time safe: yes.
void joint_reference(const RobotModel& model, const TaskAxes& axes, const TaskVector& x_d, const TaskVector& xdot_d,
                     const TaskVector& xddot_d, const JointVector& seed, const JacobianDamping& jacobian_damping,
                     const DlsSettings& ik, RobotData& at_reference, ControllerOutput& out) noexcept;

}  // namespace impctl
