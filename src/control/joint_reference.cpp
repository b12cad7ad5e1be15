#include "impctl/control/joint_reference.hpp"

namespace impctl {

void joint_reference(const RobotModel& model, const TaskAxes& axes, const TaskVector& x_d, const TaskVector& xdot_d,
                     const TaskVector& xddot_d, const JointVector& seed, const JacobianDamping& jacobian_damping,
                     const DlsSettings& ik_settings, RobotData& d, ControllerOutput& out) noexcept {
  // q_d = L^-1(x_d), from the seed; the IK leaves d with the pose and J at q_d
  const IkResult ik = inverse_kinematics_dls(model, axes, x_d, seed, ik_settings, d);
  out.ik_status = ik.status;
  out.ik_iterations = ik.iterations;
  out.q_d = ik.q;
  const DampedInverse j_inv(axes.select_rows(d.J_WE), jacobian_damping, axes);
  out.jacobian = j_inv.conditioning();
  // qdot_d = J(q_d)^-1 xdot_d
  out.qdot_d = j_inv.solve(xdot_d);
  // qddot_d = J(q_d)^-1 [xddot_d - Jdot(q_d, qdot_d) qdot_d]  (H and h at q_d are not needed)
  model.compute_motion(out.q_d, out.qdot_d, d);
  out.qddot_d = j_inv.solve(xddot_d - axes.select(d.Jdot_qdot_WE));
  out.x_d = x_d;
  out.xdot_d = xdot_d;
  out.has_reference = true;
}

}  // namespace impctl
