// PB-IC and IM-IC (pb_ic.hpp, im_ic.hpp) and what they share (reference_tracking.hpp).
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"

#include <stdexcept>
#include <string>

namespace impctl {

ReferenceTrackingController::ReferenceTrackingController(const RobotModel& model, const TaskAxes& axes,
                                                         const ImpedanceModel& impedance,
                                                         const VirtualTrajectory& trajectory, const InnerLoop& loop,
                                                         const JacobianDamping& jacobian_damping,
                                                         const DlsSettings& ik)
    : model_(model), axes_(axes), impedance_(impedance), trajectory_(trajectory), loop_(loop),
      jacobian_damping_(jacobian_damping), ik_(ik) {
  const int n = model.joint_count();
  if (ik_.lower.size() == 0 && ik_.upper.size() == 0) {
    ik_.lower.resize(n);
    ik_.upper.resize(n);
    for (int i = 0; i < n; ++i) {
      ik_.lower(i) = model.joints()[static_cast<std::size_t>(i)].position_min;
      ik_.upper(i) = model.joints()[static_cast<std::size_t>(i)].position_max;
    }
  }
  if (ik_.lower.size() != n || ik_.upper.size() != n || (ik_.posture_gain > 0.0 && ik_.posture.size() != n) ||
      !(ik_.posture_gain >= 0.0 && ik_.posture_gain <= 1.0)) {
    throw std::invalid_argument("controller: the IK's posture and ranges must have " + std::to_string(n) +
                                " entries (one per joint) and its posture_gain be in [0, 1]");
  }
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
  check_impedance_geometry(axes_, impedance);
}

void ReferenceTrackingController::track(const TaskVector& x_d, const TaskVector& xdot_d, const TaskVector& xddot_d,
                                        const JointVector& seed, const ControllerInput& in, ControllerData& data,
                                        ControllerOutput& out) const noexcept {
  // Eq. 19 at the desired configuration, then the inner loop at the measured state
  joint_reference(model_, axes_, x_d, xdot_d, xddot_d, seed, jacobian_damping_, ik_,
                  data.own<TrackingState>().at_q_d, out);
  out.tau = loop_.torque(data.robot, axes_.select_rows(data.robot.J_WE), in, out.q_d, out.qdot_d, out.qddot_d);
}

// PB-IC: the model starts at the robot's state
void PositionBasedController::do_reset(const ControllerInput& in, ControllerData& data) const noexcept {
  PositionBasedState& m = data.own<PositionBasedState>();
  model_.compute_kinematics(in.q, data.robot);
  m.x_m = axes_.coordinates(data.robot.X_WE);
  m.xdot_m = axes_.select_rows(data.robot.J_WE) * in.qdot;
  m.q_d = in.q;
}

void PositionBasedController::do_update(const ControllerInput& in, ControllerData& data,
                                     ControllerOutput& out) const noexcept {
  PositionBasedState& m = data.own<PositionBasedState>();
  TaskVector x0, xdot0;
  trajectory_.sample(in.t, x0, xdot0);
  model_.compute(in.q, in.qdot, data.robot);  // for the inner loop
  // M xddot_m = K (x_0 - x_m) + B (xdot_0 - xdot_m) - F_int at the model's current state (Eq. 4)
  const TaskVector xddot_m = impedance_.acceleration(m.x_m, m.xdot_m, x0, xdot0, in.F_int_W);
  // Eq. 19 and the inner loop (Eq. 5), the IK seeded at the last reference
  track(m.x_m, m.xdot_m, xddot_m, m.q_d, in, data, out);
  m.q_d = out.q_d;
  // advance the model to the next control instant, force held
  impedance_.step(m.x_m, m.xdot_m, x0, xdot0, in.F_int_W);
}

void InstantaneousModelController::do_update(const ControllerInput& in, ControllerData& data,
                                          ControllerOutput& out) const noexcept {
  TaskVector x0, xdot0;
  trajectory_.sample(in.t, x0, xdot0);
  RobotData& r = data.robot;
  model_.compute(in.q, in.qdot, r);
  // the instantaneous model starts at the measured state: x_im = L(q), xdot_im = J qdot
  TaskVector x_im = axes_.coordinates(r.X_WE);
  TaskVector xdot_im = axes_.select(r.V_WE);
  // predict one step ahead (Eq. 17), then its acceleration there (Eq. 18)
  impedance_.step(x_im, xdot_im, x0, xdot0, in.F_int_W);
  const TaskVector xddot_im = impedance_.acceleration(x_im, xdot_im, x0, xdot0, in.F_int_W);
  // Eq. 19 and the inner loop (Eq. 20), the IK seeded at the measured configuration
  track(x_im, xdot_im, xddot_im, in.q, in, data, out);
}

}  // namespace impctl
