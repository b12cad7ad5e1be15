#pragma once
// One prismatic joint along W's x axis: the paper's one-dimensional manipulator (Eq. 6, Fig. 1)
// as a RobotModel that the real controllers can drive. The joint coordinate is the end
// effector's x, so with the task {x}
//
//   x = L(q) = q,   J = 1,   Jdot qdot = 0,   H = M_p,   h(q, qdot) = B_p qdot + K_p q
//
// and Eq. 1, H qddot + h = tau - J^T F_int, is Eq. 6 with x_0,p = 0 and tau = -U:
//
//   M_p xddot_p = -B_p xdot_p - K_p x_p - F_int - U
//
// A controller holds a LinearAxis built from the estimated parameters (Eq. 28), the simulated
// plant one built from the true ones: the 1-D analysis's closed loops with the real DB-IC,
// PB-IC and IM-IC in them (tests/test_analysis_meets_controllers.cpp).

#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/robot_model.hpp"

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

class LinearAxis final : public RobotModel {
 public:
  /// Precondition: params.validate() is empty.
  explicit LinearAxis(const LinearAxisParams& params)
      : RobotModel({JointInfo{"axis", JointType::kPrismatic}}, {BodyInfo{"carriage", params.mass, Eigen::Vector3d::Zero()}},
                   "base", "carriage", Eigen::Vector3d::Zero(), "analytic linear axis (Eq. 6)"),
        p_(params) {}
  const LinearAxisParams& params() const noexcept { return p_; }

 protected:
  // p_WE = (q, 0, 0), R_WE = I, J_WE = e_x
  void do_compute_kinematics(RobotData& d) const noexcept override {
    d.X_WE.setIdentity();
    d.X_WE.translation().x() = d.q(0);
    d.J_WE.setZero();
    d.J_WE(0, 0) = 1.0;
  }
  void do_compute(RobotData& d) const noexcept override {
    do_compute_kinematics(d);
    d.V_WE = d.J_WE * d.qdot;
    d.Jdot_qdot_WE.setZero();  // J is constant
    d.H(0, 0) = p_.mass;       // H = M_p [kg]
    // h = B_p qdot + K_p q [N]
    d.h(0) = p_.damping * d.qdot(0) + p_.stiffness * d.q(0);
  }

 private:
  LinearAxisParams p_;
};

}  // namespace impctl
