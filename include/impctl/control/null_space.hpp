#pragma once
// A posture impedance in the null space of the task, for an arm with more joints than task
// coordinates (a 7-joint arm on a 3-D task): a joint-space spring and damper towards a posture
// q_ns, passed through a projector that keeps it out of the task.
//
//   tau_0  = K_ns (q_ns - q) - D_ns qdot                           [N m], per joint
//   tau_ns = N^T tau_0
//
//   dynamically consistent (Khatib; the default):
//     Lambda = (J H^-1 J^T)^-1,  J_bar = H^-1 J^T Lambda,  N^T = I - J^T J_bar^T
//     J H^-1 N^T = J H^-1 - (J H^-1 J^T) Lambda J H^-1 = 0: the posture torque gives the end
//     effector no acceleration, so the task-space impedance is not disturbed
//   kinematic (the option):
//     J^+ = J^T (J J^T)^-1,  N^T = (I - J^+ J)^T
//     removes the posture torque's component along J^T only; it does accelerate the end
//     effector (by J H^-1 N^T tau_0), which is why it is not the default
//
// Near a singular pose Lambda is unbounded. Inside the singular region of the task Jacobian's
// damping rule (damped_inverse.hpp: lambda > 0 there, 0 outside) the inverse of J H^-1 J^T is
// regularised by (lambda / epsilon)^2 times its mean eigenvalue: exact outside the region,
// continuous at its edge, bounded at the singularity.
//
// Real-time safe: yes (fixed-capacity types).

#include <cmath>
#include <cstdint>
#include <string>

#include "impctl/control/damped_inverse.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/robot_data.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

enum class NullSpaceProjector : std::uint8_t { kDynamicallyConsistent, kKinematic };

struct NullSpaceParams {
  bool enabled = false;
  JointVector posture;    ///< q_ns [rad]
  JointVector stiffness;  ///< K_ns per joint [N m/rad]
  JointVector damping;    ///< D_ns per joint [N m s/rad]
  NullSpaceProjector projector = NullSpaceProjector::kDynamicallyConsistent;

  /// Every problem naming prefix + field: finite, stiffness and damping >= 0 (given, even when
  /// off: a value that is not used is still not nonsense), and n entries each when enabled.
  ParamErrors validate(const std::string& prefix, int joints) const {
    ParamErrors errors;
    ParamChecker check(errors);
    const auto one = [&](const char* name, const JointVector& v, bool nonnegative, const char* unit) {
      if (!enabled && v.size() != joints) return;  // off and not sized for this arm: unused
      if (v.size() != joints) {
        check.fail(prefix + name, std::to_string(v.size()) + " entries",
                   "must have " + std::to_string(joints) + " (one per joint)");
        return;
      }
      for (int i = 0; i < joints; ++i) {
        if (!std::isfinite(v(i)) || (nonnegative && v(i) < 0.0)) {
          check.fail(joint_entry(prefix + name, i), format_number(v(i)),
                     std::string(nonnegative ? "must be a finite number >= 0 [" : "must be a finite number [") + unit + "]");
        }
      }
    };
    one("posture", posture, false, "rad");
    one("stiffness", stiffness, true, "N m/rad");
    one("damping", damping, true, "N m s/rad");
    return errors;
  }
};

/// N^T tau for the projector `kind`, at the terms in `robot` (H at its q) and the task Jacobian
/// `j` (m x n); `damping` is the task inverse's lambda this cycle and `rule` its region
/// (the regularisation above). Preconditions: robot.dynamics_valid; j.cols() == robot.n.
JointVector null_space_projection(NullSpaceProjector kind, const RobotData& robot, const TaskJacobian& j,
                                  const JointVector& tau, double damping, const JacobianDamping& rule) noexcept;

/// tau_0 = K_ns (q_ns - q) - D_ns qdot [N m]
JointVector posture_torque(const NullSpaceParams& p, const JointVector& q, const JointVector& qdot) noexcept;

}  // namespace impctl
