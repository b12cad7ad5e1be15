#pragma once
// The task-to-joint map of every controller, J^-1 v, safe near singular poses.
//
//   J^-1 v ~ J^T (J J^T + lambda^2 I)^-1 v
//
// with the damping rule of Nakamura & Hanafusa (1986) as refined by Chiaverini (1997): with
// sigma_min the smallest singular value of J and epsilon the singular region,
//   lambda^2 = 0                                         if sigma_min >= epsilon
//   lambda^2 = (1 - (sigma_min / epsilon)^2) lambda_max^2  otherwise.
// Outside the region the map is the exact inverse (pseudo-inverse for Nq > Nx); inside it the
// damping grows smoothly to lambda_max at the singularity, so that |J^-1 v| stays below
// |v| / (2 lambda) there instead of growing without bound. A Jacobian with fewer joints than
// task coordinates is always inside the region (sigma_min = 0). The status and sigma_min go into
// the controller's output. Real-time safe: yes (fixed-capacity types, no allocation).

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

/// The damping rule above; lengths in the task's unit (m for a positional task).
struct JacobianDamping {
  double singular_region = 0.02;  ///< epsilon: sigma_min below which damping starts [m]
  double max_damping = 0.02;      ///< lambda_max: the damping at a singular pose [m]

  ParamErrors validate(const std::string& prefix) const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.positive(prefix + "singular_region", singular_region, "m");
    check.nonnegative(prefix + "max_damping", max_damping, "m");
    return errors;
  }
};

enum class JacobianStatus : std::uint8_t {
  kRegular = 0,    ///< sigma_min >= epsilon: the exact inverse
  kNearSingular,   ///< damped (or J not finite: the output is then not finite, and a guard faults)
};

constexpr const char* jacobian_status_name(JacobianStatus s) {
  return s == JacobianStatus::kRegular ? "regular" : "near_singular";
}

struct JacobianConditioning {
  JacobianStatus status = JacobianStatus::kRegular;
  double sigma_min = std::numeric_limits<double>::quiet_NaN();  ///< of J [m]
  double damping = 0.0;                                          ///< lambda used [m]
};

/// One factorisation of J J^T + lambda^2 I per Jacobian (task size x n), for as many solves as
/// needed.
class DampedInverse {
 public:
  DampedInverse(const TaskJacobian& j, const JacobianDamping& rule) noexcept;

  /// J^-1 v, damped by the rule
  JointVector solve(const TaskVector& v) const noexcept { return j_.transpose() * ldlt_.solve(v); }
  const JacobianConditioning& conditioning() const noexcept { return c_; }

 private:
  TaskJacobian j_;
  Eigen::LDLT<TaskMatrix> ldlt_;
  JacobianConditioning c_;
};

}  // namespace impctl
