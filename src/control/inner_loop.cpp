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

void PdInverseDynamicsLoop::torque(const RobotData& robot, const TaskJacobian& j, const ControllerInput& in,
                                   const ControllerOutput& ref, JointVector& tau) const noexcept {
  const double a = p_.acceleration_feedforward ? 1.0 : 0.0;
  // tau = J^T F_int + h(q, qdot) + H(q) [a qddot_d + D (qdot_d - qdot) + P (q_d - q)]
  const JointVector command = a * ref.qddot_d + p_.d_gain * (ref.qdot_d - in.qdot) + p_.p_gain * (ref.q_d - in.q);
  tau = j.transpose() * in.F_int_W + robot.h + robot.H * command;
}

}  // namespace impctl
