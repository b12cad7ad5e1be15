#pragma once
// One method and its guard with everything they refer to, held together: the owning counterpart
// of make_method's borrowing MethodParts (as Drake offers owning constructors beside its
// borrowing ones). A scenario's controllers are these (RobotController); a user
// who builds the parts once for a real-time loop can still borrow them through make_method.
//
// Constant once made: each run makes its own ControllerData (make_data), so one OwnedController
// may serve any number of runs, on any threads, at once.

#include <memory>
#include <optional>

#include "impctl/control/controller.hpp"
#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/make_method.hpp"
#include "impctl/control/null_space.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/inverse_kinematics.hpp"

namespace impctl {

/// What a method is made of, by value or shared ownership.
struct ControllerSpec {
  std::shared_ptr<const RobotModel> belief;          ///< the arm the controller believes in
  TaskAxes axes = TaskAxes::translation();
  ImpedanceParams impedance = ImpedanceParams::identity(3);
  double control_period = 0.001;                     ///< [s]: DB-IC's and PB-IC's model step
  IntegrationScheme pb_scheme = IntegrationScheme::kExact;
  double im_step = 0.0;                              ///< IM-IC Delta t [s]; 0: the control period
  IntegrationScheme im_scheme = IntegrationScheme::kExact;
  InnerLoopParams pb_loop, im_loop;                  ///< n x n
  JacobianDamping jacobian_damping;
  NullSpaceParams null_space;                        ///< DB-IC's posture on a redundant arm
  DlsSettings ik;                                    ///< PB-IC's and IM-IC's Eq. 19
  std::shared_ptr<const VirtualTrajectory> trajectory;  ///< x_0(t)
  /// a GuardedController around the method (its control_period set to control_period); none: unguarded
  std::optional<GuardParams> guard;
};

class OwnedController {
 public:
  /// `trajectory`: the x_0 the method follows instead of spec.trajectory (it must outlive this);
  /// null: spec's. Throws std::invalid_argument as the methods' constructors do.
  OwnedController(ControllerSpec spec, Method method, const VirtualTrajectory* trajectory = nullptr);
  OwnedController(const OwnedController&) = delete;
  OwnedController& operator=(const OwnedController&) = delete;
  virtual ~OwnedController() = default;

  /// The method itself, unguarded.
  const ImpedanceController& method() const noexcept { return *method_; }
  /// What the robot gets: the guard around the method, or the method when unguarded.
  const ImpedanceController& controller() const noexcept { return guard_ ? *guard_ : *method_; }
  const ControllerSpec& spec() const noexcept { return spec_; }

 private:
  ControllerSpec spec_;
  ImpedanceModel pb_model_, im_model_;
  PdInverseDynamicsLoop pb_loop_, im_loop_;
  std::unique_ptr<ImpedanceController> method_;
  std::unique_ptr<GuardedController> guard_;
};

}  // namespace impctl
