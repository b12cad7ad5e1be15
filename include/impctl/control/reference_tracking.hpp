#pragma once
// What PB-IC and IM-IC share: a task-space reference (x_d, xdot_d, xddot_d), taken to the joint
// space by Eq. 19 and tracked by an inner position loop (Eqs. 5, 20). The two differ only in
// where the reference comes from: PB-IC's model, or IM-IC's instantaneous model.

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/joint_reference.hpp"
#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

/// The own part of PB-IC's and IM-IC's data: the belief at the joint reference.
struct TrackingState : ControllerState {
  explicit TrackingState(const RobotModel& belief) : at_q_d(belief.make_data()) {}
  RobotData at_q_d;  ///< the belief at the joint reference (q_d, qdot_d) of Eq. 19; the IK's scratch
};

class ReferenceTrackingController : public ImpedanceController {
 public:
  const RobotModel& model() const noexcept override { return model_; }

 private:
  std::unique_ptr<ControllerState> make_state() const override { return std::make_unique<TrackingState>(model_); }

 public:
  const TaskAxes& task_axes() const noexcept override { return axes_; }

 protected:
  /// All references must outlive the controller. `model` is the controller's belief about the
  /// robot. `ik`: Eq. 19's inverse kinematics (a posture for a redundant arm); its joint ranges,
  /// when it gives none, are the model's.
  ReferenceTrackingController(const RobotModel& model, const TaskAxes& axes, const ImpedanceModel& impedance,
                              const VirtualTrajectory& trajectory, const InnerLoop& loop,
                              const JacobianDamping& jacobian_damping, const DlsSettings& ik);

 public:
  /// Eq. 19's inverse kinematics as used (the model's joint ranges filled in)
  const DlsSettings& ik_settings() const noexcept { return ik_; }

 protected:

  /// Eq. 19 (IK seeded with `seed`), then the inner loop's torque at the measured state, whose
  /// terms data.robot holds; data's own part a TrackingState. Real-time safe: yes.
  void track(const TaskVector& x_d, const TaskVector& xdot_d, const TaskVector& xddot_d, const JointVector& seed,
             const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept;

  const RobotModel& model_;
  TaskAxes axes_;
  const ImpedanceModel& impedance_;
  const VirtualTrajectory& trajectory_;
  const InnerLoop& loop_;
  JacobianDamping jacobian_damping_;
  DlsSettings ik_;
};

}  // namespace impctl
