#pragma once
// A robot model whose masses and inertias are believed s times what they are: a robustness
// study's model error (controller_model.mass_scale, controller_model.inertia_scale).
//
// The equations of motion are linear in the inertial parameters (each link's mass, first and
// second moments), so scaling all of them scales the whole dynamics and leaves the kinematics:
//
//   every term (kAll)        H_s = s H,   h_s = s h           (Coriolis, centrifugal and gravity)
//   inertial (kInertial)     H_s = s H,   h_s = s (h - g) + g  (g = h(q, 0): gravity as the base's)
//   X_WE, J_WE, V_WE, Jdot_qdot_WE: the base's (robot_model_wrapper.hpp)
//
// Either way the task-space inertia is Lambda_s = (J H_s^-1 J^T)^-1 = s Lambda, on every axis at
// every pose: the 1-D analysis's eps_M = s - 1 exactly (docs/tuning.md, "On a contact scenario").
// kInertial is that error alone; kAll adds the gravity error a heavier arm also brings (a force
// the 1-D loop does not have).
// Real-time safe: compute() calls the base's (kInertial: twice, the second at rest), then
// fixed-capacity arithmetic.

#include <memory>

#include "impctl/robot/robot_model_wrapper.hpp"

namespace impctl {

class RobotWithScaledDynamics final : public RobotModelWrapper {
 public:
  enum class Terms { kAll, kInertial };

  /// Precondition: factor > 0 and finite (else std::invalid_argument).
  RobotWithScaledDynamics(std::shared_ptr<const RobotModel> base, double factor, Terms terms = Terms::kAll);

  double factor() const noexcept { return factor_; }
  Terms terms() const noexcept { return terms_; }

 private:
  struct Workspace;
  void add_dynamics(RobotData& data) const noexcept override;
  std::unique_ptr<RobotWorkspace> make_workspace() const override;

  double factor_;
  Terms terms_;
};

/// `arm` believed with every mass times `mass_scale` (kAll), then its inertia times
/// `inertia_scale` (kInertial); a factor of 1 adds no wrapper. Preconditions as the constructor's.
std::shared_ptr<const RobotModel> with_scaled_dynamics(std::shared_ptr<const RobotModel> arm, double mass_scale,
                                                       double inertia_scale);

}  // namespace impctl
