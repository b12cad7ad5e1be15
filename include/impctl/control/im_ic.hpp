#pragma once
// IM-IC, instantaneous-model impedance control (the paper's Eqs. 16-20):
//
//   x_im(t) = L(q), xdot_im(t) = J qdot                        re-initialised at the robot
//   (x_im, xdot_im)(t + Delta t): Eq. 16 integrated over Delta t with x_0, xdot_0, F_int held (Eq. 17)
//   xddot_im(t + Delta t) = M^-1 {K [x_0 - x_im] + B [xdot_0 - xdot_im] - F_int}   (Eq. 18)
//   (q_d, qdot_d, qddot_d) from the prediction                 (Eq. 19)
//   tau = J^T F_int + h + H [qddot_d + D (qdot_d - qdot) + P (q_d - q)]   (Eq. 20)
//
// The prediction uses the ImpedanceModel's one-step map, whose step is Delta t (the control
// period by default). As Delta t -> 0 IM-IC tends to DB-IC (Sec. 4.2).

#include "impctl/control/reference_tracking.hpp"

namespace impctl {

class InstantaneousModelController final : public ReferenceTrackingController {
 public:
  /// `instantaneous_model.step()` is Delta t.
  InstantaneousModelController(const RobotModel& model, const TaskAxes& axes, const ImpedanceModel& instantaneous_model,
                               const VirtualTrajectory& trajectory, const InnerLoop& loop,
                               const JacobianDamping& jacobian_damping = {}, const DlsSettings& ik = {})
      : ReferenceTrackingController(model, axes, instantaneous_model, trajectory, loop, jacobian_damping, ik) {}

  Method method() const noexcept override { return Method::kInstantaneousModel; }

 private:
  void do_reset(const ControllerInput&, ControllerData&) const noexcept override {}
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override;
};

}  // namespace impctl
