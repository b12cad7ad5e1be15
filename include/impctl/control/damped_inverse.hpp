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
// the controller's output.
//
// A 6-D task mixes units: J's translational rows are in m (per rad of joint), its rotational
// rows in rad. Each unit has its own region and damping (epsilon_t, lambda_t in m; epsilon_r,
// lambda_r in rad), and the rule acts on the Jacobian scaled row by row to the region,
// J~ = diag(1/epsilon) J:
//   s = 1 - sigma_min(J~)^2 where sigma_min(J~) < 1 (else 0),
//   J^-1 v ~ J^T (J J^T + s diag(lambda^2))^-1 v,
// which is the rule above for a translational task. Real-time safe: yes (fixed-capacity types,
// no allocation).

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

/// The damping rule above.
struct JacobianDamping {
  double singular_region = 0.02;  ///< epsilon_t: sigma_min below which damping starts [m]
  double max_damping = 0.02;      ///< lambda_t: the damping at a singular pose [m]
  double singular_region_rotation = 0.05;  ///< epsilon_r, for a task's rotational rows [rad]
  double max_damping_rotation = 0.05;      ///< lambda_r [rad]

  ParamErrors validate(const std::string& prefix) const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.positive(prefix + "singular_region", singular_region, "m");
    check.nonnegative(prefix + "max_damping", max_damping, "m");
    check.positive(prefix + "singular_region_rotation", singular_region_rotation, "rad");
    check.nonnegative(prefix + "max_damping_rotation", max_damping_rotation, "rad");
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
  /// of J [m]; for a task with rotation, epsilon_t sigma_min(J~) (the scaled Jacobian's, in m)
  double sigma_min = std::numeric_limits<double>::quiet_NaN();
  double damping = 0.0;  ///< lambda used [m]; with rotation, lambda_t sqrt(s)
};

/// One factorisation of A = J J^T + lambda^2 I per Jacobian (task size x n), for as many solves as
/// needed: for a task of 1 to 3 coordinates A's inverse by cofactors (A is at worst conditioned as
/// (sigma_max / epsilon)^2, since the damping starts below epsilon), for more, or for an A that is
/// near singular (damping off at a singular pose), an LDLT.
class DampedInverse {
 public:
  /// J's rows in one unit (a translational task)
  DampedInverse(const TaskJacobian& j, const JacobianDamping& rule) noexcept;
  /// J's rows those of `axes` (m and rad rows scaled apart when it has rotational ones)
  DampedInverse(const TaskJacobian& j, const JacobianDamping& rule, const TaskAxes& axes) noexcept;

  /// J^-1 v, damped by the rule
  JointVector solve(const TaskVector& v) const noexcept {
    return j_.transpose() * (small_ ? TaskVector(inverse_ * v) : TaskVector(ldlt_.solve(v)));
  }
  const JacobianConditioning& conditioning() const noexcept { return c_; }

 private:
  DampedInverse(const TaskJacobian& j, const JacobianDamping& rule, const TaskAxes& axes, int) noexcept;
  void factorize(const TaskMatrix& a) noexcept;
  TaskJacobian j_;
  bool small_ = false;    ///< m <= 3 and A regular: inverse_ holds A^-1
  TaskMatrix inverse_;
  Eigen::LDLT<TaskMatrix> ldlt_;
  JacobianConditioning c_;
};

}  // namespace impctl
