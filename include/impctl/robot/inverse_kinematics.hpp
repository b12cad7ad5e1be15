#pragma once
// Inverse kinematics, q = L^-1(x), by damped least squares, for any RobotModel and task:
//
//   x = L(q), the pose's task coordinates; J = S J_WE(q)      (task_axes.hpp)
//   e_k = x (-) L(q_k)                                         (on SO(3) for the orientation)
//   q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 e_k
//
// from a seed (the previous solution, for continuity) until |e| <= tolerance, in at most
// max_iterations steps. For a redundant arm this alone is the minimum-norm step from the seed:
// repeated every cycle, the arm's self-motion drifts. Two options keep it where it belongs:
//   posture: before the iterations, one step in the null space towards q_ns,
//     q_0 = seed + posture_gain (I - J^+ J)(q_ns - seed)
//     (J^+ = J^T (J J^T)^-1 at the seed): a fraction of the posture error each call, no task motion
//     to first order;
//   joint ranges [lower, upper]: a step that takes a joint beyond its range stops it there and
//     locks it (its column of J zeroed) for the remaining iterations, so that the other joints
//     solve the task; a target reached only beyond a range gives kJointLimit.
// Real-time safe: yes (bounded iterations, fixed-capacity types, the caller's RobotData as
// scratch).

#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

enum class IkStatus {
  kOk,            ///< |x - L(q)| <= tolerance
  kOutOfReach,    ///< x lies outside the workspace; q is the nearest configuration found
  kNotConverged,  ///< iterations exhausted; q is the best found
  kJointLimit,    ///< not reached with the joints within their ranges; q is within them
};

constexpr const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kNotConverged: return "not_converged";
    case IkStatus::kJointLimit: return "joint_limit";
  }
  return "?";
}

struct IkResult {
  JointVector q;  ///< [rad or m]
  IkStatus status = IkStatus::kNotConverged;
  double residual = 0.0;  ///< |x (-) L(q)| [m, rad]
  int iterations = 0;
  int locked_joints = 0;  ///< joints stopped at a range
};

struct DlsSettings {
  double damping = 1e-3;     ///< lambda [m]
  double tolerance = 1e-12;  ///< on |x (-) L(q)| [m, rad]
  int max_iterations = 100;
  JointVector posture;       ///< q_ns [rad]; empty: no posture step
  double posture_gain = 0.0;  ///< the fraction of the posture error removed per call, in [0, 1]
  JointVector lower;         ///< joint ranges [rad]; empty: none
  JointVector upper;
};

/// The DLS iteration above. Preconditions: axes.unsupported_reason() empty; x.size() == axes.size();
/// seed.size() == model.joint_count(); `scratch` made by model.make_data() (its pose and J are
/// left at the result).
IkResult inverse_kinematics_dls(const RobotModel& model, const TaskAxes& axes, const TaskVector& x,
                                const JointVector& seed, const DlsSettings& settings, RobotData& scratch) noexcept;

}  // namespace impctl
