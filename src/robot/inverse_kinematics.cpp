#include "impctl/robot/inverse_kinematics.hpp"

#include <Eigen/Cholesky>

namespace impctl {

IkResult inverse_kinematics_dls(const RobotModel& model, const TaskAxes& axes, const TaskVector& x,
                                const JointVector& seed, const DlsSettings& s, RobotData& d) noexcept {
  IkResult r;
  r.q = seed;
  const int m = axes.size();
  const auto error_at = [&](const JointVector& q) {
    model.compute_kinematics(q, d);
    return axes.difference(x, axes.coordinates(d.X_WE));
  };
  TaskVector error = error_at(r.q);
  double previous = error.norm();
  int stalled = 0;
  for (r.iterations = 0; r.iterations < s.max_iterations; ++r.iterations) {
    r.residual = error.norm();
    if (r.residual <= s.tolerance) {
      r.status = IkStatus::kOk;
      return r;
    }
    const TaskJacobian j = axes.select_rows(d.J_WE);
    const TaskMatrix jjt = j * j.transpose() + s.damping * s.damping * TaskMatrix::Identity(m, m);
    // q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x - L(q_k))
    r.q += j.transpose() * jjt.ldlt().solve(error);
    error = error_at(r.q);
    // a residual that stops shrinking while far from zero: the target is out of reach
    stalled = error.norm() > 0.999 * previous ? stalled + 1 : 0;
    previous = error.norm();
    if (stalled >= 5 && previous > 1e3 * s.tolerance) {
      r.residual = previous;
      r.status = IkStatus::kOutOfReach;
      return r;
    }
  }
  r.residual = error.norm();
  r.status = r.residual <= s.tolerance ? IkStatus::kOk : IkStatus::kNotConverged;
  return r;
}

}  // namespace impctl
