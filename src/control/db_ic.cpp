#include "impctl/control/db_ic.hpp"

#include <stdexcept>

namespace impctl {

DynamicsBasedController::DynamicsBasedController(const RobotModel& model, const TaskAxes& axes,
                                                 const ImpedanceModel& impedance, const VirtualTrajectory& trajectory,
                                                 const JacobianDamping& jacobian_damping,
                                                 const NullSpaceParams& null_space)
    : model_(model), axes_(axes), impedance_(impedance), trajectory_(trajectory), jacobian_damping_(jacobian_damping),
      null_space_(null_space) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
  check_impedance_geometry(axes_, impedance);
  if (const ParamErrors e = null_space.validate("null_space.", model.joint_count()); !e.empty()) {
    throw std::invalid_argument("DynamicsBasedController: " + e.front().message());
  }
}

void DynamicsBasedController::do_update(const ControllerInput& in, ControllerData& data,
                                     ControllerOutput& out) const noexcept {
  TaskVector x0, xdot0;
  trajectory_.sample(in.t, x0, xdot0);
  RobotData& r = data.robot;
  model_.compute(in.q, in.qdot, r);
  const TaskJacobian j = axes_.select_rows(r.J_WE);
  const TaskVector x = axes_.coordinates(r.X_WE);
  const TaskVector xdot = axes_.select(r.V_WE);
  // xddot* = M^-1 {K [x_0 (-) L(q)] + B (xdot_0 - J qdot) - F_int}     ((-): on SO(3) for rotation)
  const TaskVector xddot = impedance_.acceleration(x, xdot, x0, xdot0, in.F_int_W);
  // qddot = J^-1 (xddot* - Jdot qdot), damped near singular poses (damped_inverse.hpp)
  const DampedInverse j_inv(j, jacobian_damping_, axes_);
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

}  // namespace impctl
