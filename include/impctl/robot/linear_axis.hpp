#pragma once
// One prismatic joint: the paper's one-dimensional manipulator (Eq. 6, Fig. 1) as a robot that
// the real controllers can drive. The joint coordinate is the end-effector position, so
//
//   x = L(q) = q,   J = 1,   Jdot qdot = 0,   H = M_p,   h(q, qdot) = B_p qdot + K_p q
//
// and Eq. 1, H qddot + h = tau - J^T F_int, is Eq. 6 with x_0,p = 0 and tau = -U:
//
//   M_p xddot_p = -B_p xdot_p - K_p x_p - F_int - U
//
// A controller holds a LinearAxis built from the estimated parameters (Eq. 28), the simulated
// plant one built from the true ones: the 1-D analysis's closed loops with the real DB-IC,
// PB-IC and IM-IC classes in them (tests/test_analysis_meets_controllers.cpp).

#include <cmath>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/fixed_robot_model.hpp"

namespace impctl {

struct LinearAxisParams {
  double mass = 1.0;       ///< M_p [kg]
  double damping = 0.0;    ///< B_p [N s/m]
  double stiffness = 0.0;  ///< K_p [N/m], the spring to x = 0

  ParamErrors validate(const std::string& prefix = "axis.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.positive(prefix + "mass", mass, "kg");
    // an estimate may be off either way (Eq. 28), so negative damping and stiffness are legal
    check.finite(prefix + "damping", damping, "N s/m");
    check.finite(prefix + "stiffness", stiffness, "N/m");
    return errors;
  }
};

class LinearAxis final : public FixedRobotModel<1, 1> {
 public:
  /// Precondition: params.validate() is empty.
  explicit LinearAxis(const LinearAxisParams& params) : p_(params) {}
  const LinearAxisParams& params() const noexcept { return p_; }

  /// x = q [m]
  TaskVector forward_kinematics(const JointVector& q) const noexcept override { return q; }
  /// J = 1
  Jacobian jacobian(const JointVector&) const noexcept override { return Jacobian::Ones(); }
  /// Jdot qdot = 0: J is constant
  TaskVector jacobian_dot_qdot(const JointVector&, const JointVector&) const noexcept override {
    return TaskVector::Zero();
  }
  /// H = M_p [kg]
  JointMatrix inertia(const JointVector&) const noexcept override { return JointMatrix::Constant(p_.mass); }
  /// h = B_p qdot + K_p q [N]
  JointVector bias(const JointVector& q, const JointVector& qdot) const noexcept override {
    return p_.damping * qdot + p_.stiffness * q;
  }
  /// q = x, exactly
  IkResult<1> inverse_kinematics(const TaskVector& x, const JointVector&) const noexcept override {
    IkResult<1> r;
    r.q = x;
    r.status = x.allFinite() ? IkStatus::kOk : IkStatus::kNotConverged;
    r.iterations = 0;
    r.residual = 0.0;
    return r;
  }

 private:
  LinearAxisParams p_;
};

}  // namespace impctl
