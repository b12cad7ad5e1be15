#pragma once
// Everything a controller changes while it runs (Model/Data, as RobotModel/RobotData): the
// terms of its robot model at the measured state and at the joint reference, PB-IC's model
// state, and the guard's memory. A controller object is constant; each run (each thread) owns
// one ControllerData, made once by the controller's make_data() and sized there.

#include "impctl/control/guard_state.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct ControllerData {
  /// Sized for `belief` (n joints) and a task of m coordinates. Not real-time.
  ControllerData(const RobotModel& belief, int task_size)
      : robot(belief.make_data()),
        reference(belief.make_data()),
        x_m(TaskVector::Zero(task_size)),
        xdot_m(TaskVector::Zero(task_size)),
        q_d(JointVector::Zero(belief.joint_count())),
        guard(belief.joint_count(), task_size) {}
  RobotData robot;      ///< the belief at the measured (q, qdot): one compute() per cycle
  RobotData reference;  ///< the belief at the joint reference (q_d, qdot_d) of Eq. 19; the IK's scratch
  TaskVector x_m;       ///< PB-IC's model position [m]
  TaskVector xdot_m;    ///< PB-IC's model velocity [m/s]
  JointVector q_d;      ///< PB-IC: the last joint reference, the next IK's seed [rad]
  GuardState guard;     ///< GuardedController's memory
  bool reset_done = false;  ///< set by ImpedanceController::reset(); update() needs it
};

}  // namespace impctl
