#pragma once
// Inverse kinematics of a translational task, q = L^-1(x), by damped least squares, for any
// RobotModel:
//
//   x = L(q) = S p_WE(q),  J = S J_WE(q)                 (S: the task's axes, task_axes.hpp)
//   q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x - L(q_k))
//
// from a seed (the previous solution, for continuity) until |x - L(q)| <= tolerance, in at most
// max_iterations steps. For a redundant arm this is the minimum-norm step from the seed, with
// no posture or joint limits (those come with the null space). Real-time safe: yes (bounded
// iterations, fixed-capacity types, the caller's RobotData as scratch).

#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

enum class IkStatus {
  kOk,            ///< |x - L(q)| <= tolerance
  kOutOfReach,    ///< x lies outside the workspace; q is the nearest configuration found
  kNotConverged,  ///< iterations exhausted; q is the best found
};

constexpr const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kNotConverged: return "not_converged";
  }
  return "?";
}

struct IkResult {
  JointVector q;  ///< [rad or m]
  IkStatus status = IkStatus::kNotConverged;
  double residual = 0.0;  ///< |x - L(q)| [m]
  int iterations = 0;
};

struct DlsSettings {
  double damping = 1e-3;     ///< lambda [m]
  double tolerance = 1e-12;  ///< on |x - L(q)| [m]
  int max_iterations = 100;
};

/// The DLS iteration above. Preconditions: axes.translational_only(); x.size() == axes.size();
/// seed.size() == model.joint_count(); `scratch` made by model.make_data() (its pose and J are
/// left at the result).
IkResult inverse_kinematics_dls(const RobotModel& model, const TaskAxes& axes, const TaskVector& x,
                                const JointVector& seed, const DlsSettings& settings, RobotData& scratch) noexcept;

}  // namespace impctl
