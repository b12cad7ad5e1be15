#pragma once
// What a controller reads each cycle and what it gives back.
//
// The caller measures q, qdot and F_int (the force the end effector exerts on the environment,
// in the task's coordinates of W: F_int_W's components along the task axes), passes the time,
// and gets the joint torque; PB-IC and IM-IC also give their joint reference (q_d, qdot_d,
// qddot_d of Eq. 19), which a position-controlled robot takes instead of torque. Sizes: n joints,
// m task coordinates, both known at run time (fixed-capacity types: no heap).

#include <limits>

#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/guard_fault.hpp"
#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/joint_space.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct ControllerInput {
  ControllerInput() = default;
  /// zeros, n joints and m task coordinates
  ControllerInput(int joints, int task_size)
      : q(JointVector::Zero(joints)),
        qdot(JointVector::Zero(joints)),
        F_int_W(TaskVector::Zero(task_size)),
        tau_measured(JointVector::Constant(joints, std::numeric_limits<double>::quiet_NaN())) {}
  JointVector q;         ///< measured [rad or m]
  JointVector qdot;      ///< measured [rad/s or m/s]
  TaskVector F_int_W;    ///< on the environment, along the task axes of W [N]
  double t = 0.0;        ///< [s]
  double measurement_age = 0.0;  ///< how old q, qdot, F_int are at t [s], as the caller's driver knows it
  /// the torque the robot applies now [N m], where the driver knows it (NaN: not known): a
  /// guard's reset() starts its torque-rate limit there, for a bumpless activation
  JointVector tau_measured;
};

struct ControllerOutput {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ControllerOutput() = default;
  /// tau = 0, the references NaN; n joints, m task coordinates
  ControllerOutput(int joints, int task_size)
      : tau(JointVector::Zero(joints)),
        q_d(JointVector::Constant(joints, kNaN)),
        qdot_d(JointVector::Constant(joints, kNaN)),
        qddot_d(JointVector::Constant(joints, kNaN)),
        x_d(TaskVector::Constant(task_size, kNaN)),
        xdot_d(TaskVector::Constant(task_size, kNaN)) {}
  JointVector tau;             ///< joint torque [N m or N]
  bool has_reference = false;  ///< PB-IC, IM-IC: the fields below are the joint reference
  JointVector q_d;             ///< [rad]
  JointVector qdot_d;          ///< [rad/s]
  JointVector qddot_d;         ///< [rad/s^2]
  /// task-space reference: PB-IC's model state x_m, IM-IC's prediction x_im(t + Delta t); for
  /// DB-IC the commanded end-effector acceleration's target is not a position, so NaN [m, m/s]
  TaskVector x_d;
  TaskVector xdot_d;
  IkStatus ik_status = IkStatus::kOk;
  int ik_iterations = 0;          ///< DLS iterations of Eq. 19's IK this cycle (PB-IC, IM-IC)
  JacobianConditioning jacobian;  ///< of the Jacobian the task-to-joint map inverted this cycle
  GuardDiagnostics guard;         ///< filled by GuardedController; default for a bare controller
  /// update() on data that this controller's reset() never activated (never reset, or made by
  /// another controller): tau is 0 and nothing else was computed
  bool not_reset = false;
};

}  // namespace impctl
