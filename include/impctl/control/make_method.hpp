#pragma once
// One of the three methods, made from the parts every scenario has: the belief, the task, the
// impedance models, the virtual trajectory and the inner loops.

#include <memory>

#include "impctl/control/controller.hpp"
#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/null_space.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/inverse_kinematics.hpp"

namespace impctl {

/// Every reference must outlive the controller made from it.
struct MethodParts {
  const RobotModel& belief;
  const TaskAxes& axes;
  const ImpedanceModel& pb_model;  ///< DB-IC's and PB-IC's (the control period)
  const ImpedanceModel& im_model;  ///< IM-IC's (its Delta t)
  const VirtualTrajectory& trajectory;
  const InnerLoop& pb_loop;
  const InnerLoop& im_loop;
  JacobianDamping jacobian_damping;
  NullSpaceParams null_space;  ///< DB-IC's posture
  DlsSettings ik;              ///< PB-IC's and IM-IC's Eq. 19
};

/// DB-IC, PB-IC or IM-IC. Throws std::invalid_argument as their constructors do.
std::unique_ptr<ImpedanceController> make_method(Method method, const MethodParts& parts);

}  // namespace impctl
