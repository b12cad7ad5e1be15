#include "impctl/control/inner_loop.hpp"

#include "impctl/numeric/matrix_checks.hpp"

namespace impctl {

ParamErrors InnerLoopParams::validate(const std::string& prefix, int joints) const {
  ParamErrors errors;
  ParamChecker check(errors);
  const auto one = [&](const char* name, const JointMatrix& m) {
    if (m.rows() != joints || m.cols() != joints) {
      check.fail(prefix + name, std::to_string(m.rows()) + " x " + std::to_string(m.cols()),
                 "must be " + std::to_string(joints) + " x " + std::to_string(joints) + " (one row and column per joint)");
      return;
    }
    check_spsd(check, prefix + name, m);
  };
  one("p_gain", p_gain);
  one("d_gain", d_gain);
  return errors;
}

JointVector PdInverseDynamicsLoop::torque(const RobotData& robot, const TaskJacobian& j, const ControllerInput& in,
                                          const JointVector& q_d, const JointVector& qdot_d,
                                          const JointVector& qddot_d) const noexcept {
  const double a = p_.acceleration_feedforward ? 1.0 : 0.0;
  // tau = J^T F_int + h(q, qdot) + H(q) [a qddot_d + D (qdot_d - qdot) + P (q_d - q)]
  const JointVector command = a * qddot_d + p_.d_gain * (qdot_d - in.qdot) + p_.p_gain * (q_d - in.q);
  return j.transpose() * in.F_int_W + robot.h + robot.H * command;
}

}  // namespace impctl
