#pragma once
// What a GuardedController (guarded_controller.hpp) remembers from one cycle to the next: the
// latched fault and the last values its limits and checks compare against. Part of a
// ControllerData, so that one guard serves many runs at once.

#include <limits>

#include "impctl/control/guard_fault.hpp"
#include "impctl/robot/joint_space.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct GuardState {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  GuardState() = default;
  GuardState(int joints, int task_size)
      : last_tau(JointVector::Zero(joints)),
        last_q_d(JointVector::Zero(joints)),
        last_valid_q(JointVector::Zero(joints)),
        last_force(TaskVector::Constant(task_size, kNaN)) {}
  Fault fault = Fault::kNone;
  double last_t = kNaN;        ///< [s]
  JointVector last_tau;        ///< the last torque output [N m]
  JointVector last_q_d;        ///< the last joint reference output (or q at reset) [rad]
  bool seeded = false;         ///< last_q_d holds a safe reference (or the configuration at reset)
  bool reference_interface = false;  ///< the wrapped controller gives a joint reference
  int stuck_count = 0;         ///< repeats of the same non-zero force reading
  JointVector last_valid_q;    ///< the last measured q that passed every check [rad]
  bool have_valid_q = false;
  TaskVector last_force;       ///< the last F_int reading [N]
};

}  // namespace impctl
