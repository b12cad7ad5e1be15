#include "impctl/robot/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

namespace impctl {

IkResult inverse_kinematics_dls(const RobotModel& model, const TaskAxes& axes, const TaskVector& x,
                                const JointVector& seed, const DlsSettings& s, RobotData& d) noexcept {
  IkResult r;
  r.q = seed;
  const int m = axes.size();
  const int n = static_cast<int>(seed.size());
  const bool ranged = s.lower.size() == n && s.upper.size() == n;
  JointVector unlocked = JointVector::Ones(n);  // 0 for a joint stopped at its range
  const auto error_at = [&](const JointVector& q) {
    model.compute_kinematics(q, d);
    return axes.difference(x, axes.coordinates(d.X_WE));
  };
  // q beyond a range stops there, and its joint is locked
  const auto keep_in_range = [&](JointVector& q) {
    if (!ranged) return;
    for (int i = 0; i < n; ++i) {
      if (q(i) < s.lower(i) || q(i) > s.upper(i)) {
        q(i) = std::clamp(q(i), s.lower(i), s.upper(i));
        if (unlocked(i) != 0.0) ++r.locked_joints;
        unlocked(i) = 0.0;
      }
    }
  };
  TaskVector error = error_at(r.q);
  if (s.posture_gain > 0.0 && s.posture.size() == n) {
    // q_0 = seed + gain (I - J^+ J)(q_ns - seed)
    const TaskJacobian j = axes.select_rows(d.J_WE);
    const TaskMatrix jjt = j * j.transpose() + s.damping * s.damping * TaskMatrix::Identity(m, m);
    const JointVector towards = s.posture - r.q;
    const JointVector in_null = towards - j.transpose() * jjt.ldlt().solve(TaskVector(j * towards));
    r.q += s.posture_gain * in_null;
    keep_in_range(r.q);
    error = error_at(r.q);
  }
  double previous = error.norm();
  int stalled = 0;
  for (r.iterations = 0; r.iterations < s.max_iterations; ++r.iterations) {
    r.residual = error.norm();
    if (r.residual <= s.tolerance) {
      r.status = IkStatus::kOk;
      return r;
    }
    TaskJacobian j = axes.select_rows(d.J_WE);
    if (r.locked_joints > 0) j = j * unlocked.asDiagonal();  // the locked joints' columns zeroed
    const TaskMatrix jjt = j * j.transpose() + s.damping * s.damping * TaskMatrix::Identity(m, m);
    // q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x (-) L(q_k))
    r.q += j.transpose() * jjt.ldlt().solve(error);
    keep_in_range(r.q);
    error = error_at(r.q);
    // a residual that stops shrinking while far from zero: the target is out of reach
    stalled = error.norm() > 0.999 * previous ? stalled + 1 : 0;
    previous = error.norm();
    if (stalled >= 5 && previous > 1e3 * s.tolerance) {
      r.residual = previous;
      r.status = r.locked_joints > 0 ? IkStatus::kJointLimit : IkStatus::kOutOfReach;
      return r;
    }
  }
  r.residual = error.norm();
  r.status = r.residual <= s.tolerance ? IkStatus::kOk
                                       : (r.locked_joints > 0 ? IkStatus::kJointLimit : IkStatus::kNotConverged);
  return r;
}

}  // namespace impctl
