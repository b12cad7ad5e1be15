#pragma once
// The inner position loop of PB-IC and IM-IC (Eqs. 5 and 20), PD with dynamic compensation:
//
//   tau = J^T F_int + h(q, qdot) + H(q) [a qddot_d + D (qdot_d - qdot) + P (q_d - q)]
//
// with a = 1 (the paper) or a = 0 (no acceleration feed-forward, as an industrial servo).
// +J^T F_int cancels the contact force under impctl's sign convention (docs/notation.md).

#include <string>

#include "impctl/control/controller_io.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/robot_data.hpp"

namespace impctl {

struct InnerLoopParams {
  JointMatrix p_gain;  ///< P [1/s^2], joint space, per unit inertia (n x n)
  JointMatrix d_gain;  ///< D [1/s] (n x n)
  bool acceleration_feedforward = true;

  /// P = D = 0, n x n
  static InnerLoopParams zero(int joints) {
    InnerLoopParams p;
    p.p_gain = p.d_gain = JointMatrix::Zero(joints, joints);
    return p;
  }
  /// P and D n x n, symmetric and positive semi-definite: a negative direction would push the
  /// joint away from its reference.
  ParamErrors validate(const std::string& prefix, int joints) const;
};

/// From the joint reference (q_d, qdot_d, qddot_d of Eq. 19) and the measurement to a torque.
/// Replaceable: a user's own position controller implements this. Real-time safe: torque() must be.
class InnerLoop {
 public:
  virtual ~InnerLoop() = default;
  /// The joint torque [N m] that tracks the reference q_d [rad], qdot_d [rad/s], qddot_d
  /// [rad/s^2]. `robot`: the controller's model at the measured (q, qdot) of `in`; `j`: its task
  /// Jacobian there.
  virtual JointVector torque(const RobotData& robot, const TaskJacobian& j, const ControllerInput& in,
                             const JointVector& q_d, const JointVector& qdot_d,
                             const JointVector& qddot_d) const noexcept = 0;
};

/// PD with dynamic compensation (Eqs. 5 and 20), with or without the acceleration feed-forward.
class PdInverseDynamicsLoop final : public InnerLoop {
 public:
  /// Precondition: params.validate(...) is empty.
  explicit PdInverseDynamicsLoop(const InnerLoopParams& p) : p_(p) {}
  const InnerLoopParams& params() const noexcept { return p_; }

  JointVector torque(const RobotData& robot, const TaskJacobian& j, const ControllerInput& in, const JointVector& q_d,
                     const JointVector& qdot_d, const JointVector& qddot_d) const noexcept override;

 private:
  InnerLoopParams p_;
};

}  // namespace impctl
