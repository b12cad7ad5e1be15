#pragma once
// PB-IC, position-based impedance control (inner/outer, admittance; the paper's Eqs. 4-5):
//
//   M xddot_m = K (x_0 - x_m) + B (xdot_0 - xdot_m) - F_int       the model, driven by the
//                                                                 measured force only
//   (q_d, qdot_d, qddot_d) from (x_m, xdot_m, xddot_m)            Eq. 19
//   tau = J^T F_int + h + H [qddot_d + D (qdot_d - qdot) + P (q_d - q)]   Eq. 5
//
// The model starts at the robot's state on reset() and then evolves independently of the
// robot's actual position: when the robot is pushed off it, the inner loop's own impedance
// (P, D) decides how it returns (Sec. 2.2.3). The model advances one control period per update,
// with the force measured in that cycle held. Its state is its own part of the ControllerData
// (PositionBasedState: x_m, xdot_m, the last q_d).

#include "impctl/control/reference_tracking.hpp"

namespace impctl {

/// PB-IC's own part of its data
struct PositionBasedState final : TrackingState {
  PositionBasedState(const RobotModel& belief, int task_size)
      : TrackingState(belief),
        x_m(TaskVector::Zero(task_size)),
        xdot_m(TaskVector::Zero(task_size)),
        q_d(JointVector::Zero(belief.joint_count())) {}
  TaskVector x_m;     ///< the model's position [m] (rotational axes: rad)
  TaskVector xdot_m;  ///< the model's velocity [m/s]
  JointVector q_d;    ///< the last joint reference, the next IK's seed [rad]
};

class PositionBasedController final : public ReferenceTrackingController {
 public:
  /// `impedance.step()` is the control period: the model advances by it each update.
  PositionBasedController(const RobotModel& model, const TaskAxes& axes, const ImpedanceModel& impedance,
                          const VirtualTrajectory& trajectory, const InnerLoop& loop,
                          const JacobianDamping& jacobian_damping = {}, const DlsSettings& ik = {})
      : ReferenceTrackingController(model, axes, impedance, trajectory, loop, jacobian_damping, ik) {}

  Method method() const noexcept override { return Method::kPositionBased; }

 private:
  std::unique_ptr<ControllerState> make_state() const override {
    return std::make_unique<PositionBasedState>(model_, task_size());
  }
  void do_reset(const ControllerInput& in, ControllerData& data) const noexcept override;
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override;
};

}  // namespace impctl
