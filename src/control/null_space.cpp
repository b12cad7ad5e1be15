#include "impctl/control/null_space.hpp"

#include <Eigen/Cholesky>

namespace impctl {

JointVector null_space_projection(NullSpaceProjector kind, const RobotData& robot, const TaskJacobian& j,
                                  const JointVector& tau, double damping, const JacobianDamping& rule) noexcept {
  const int m = static_cast<int>(j.rows());
  const double r = damping / rule.singular_region;
  if (kind == NullSpaceProjector::kKinematic) {
    // N^T tau = tau - J^T (J^+)^T tau = tau - J^T (J J^T)^-1 J tau
    // trace(J J^T) = |J|_F^2
    const TaskMatrix jjt = j * j.transpose() + (r * r * j.squaredNorm() / m) * TaskMatrix::Identity(m, m);
    return tau - j.transpose() * jjt.ldlt().solve(TaskVector(j * tau));
  }
  // N^T tau = tau - J^T Lambda J H^-1 tau,  Lambda^-1 = J H^-1 J^T
  const Eigen::LDLT<JointMatrix> h(robot.H);
  const JointVector h_inv_tau = h.solve(tau);
  const TaskJacobian h_inv_jt = h.solve(j.transpose()).transpose();  // (H^-1 J^T)^T, m x n
  // trace(J H^-1 J^T) = sum_ij J_ij (H^-1 J^T)^T_ij
  const double trace = (j.array() * h_inv_jt.array()).sum();
  const TaskMatrix mobility = j * h_inv_jt.transpose() + (r * r * trace / m) * TaskMatrix::Identity(m, m);
  return tau - j.transpose() * mobility.ldlt().solve(TaskVector(j * h_inv_tau));
}

JointVector posture_torque(const NullSpaceParams& p, const JointVector& q, const JointVector& qdot) noexcept {
  return p.stiffness.cwiseProduct(p.posture - q) - p.damping.cwiseProduct(qdot);
}

}  // namespace impctl
