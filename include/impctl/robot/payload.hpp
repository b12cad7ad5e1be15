#pragma once
// A tool (payload) rigidly attached to a robot's end effector: its mass, centre of mass and
// inertia added to the robot's equations. The same arm with a tool as heavy as believed, or
// twice as heavy, is then two RobotModels over one shared base model.
//
// With r = R_WE c_E the centre of mass relative to E's origin (in W), w and the bias terms of
// the base (RobotData: J_WE = [J_v; J_w], Jdot_qdot_WE = [a_v; a_w]):
//
//   J_c   = J_v - [r]x J_w                                  (v_c = v + w x r)
//   a_c   = a_v + a_w x r + w x (w x r)                     (the c's acceleration at qddot = 0)
//   I_W   = R_WE I_E R_WE^T                                  (about the centre of mass)
//   H    += m J_c^T J_c + J_w^T I_W J_w
//   h    += J_c^T m (a_c - g_W) + J_w^T (I_W a_w + w x I_W w)
//
// (Newton for the mass, Euler for its rotation; tests/test_wrench.cpp checks them against KDL
// with the tool as a URDF link). Kinematics (X_WE, J_WE) are the base's: E does not move
// (robot_model_wrapper.hpp). Real-time safe: yes (compute() calls the base's, then fixed-size
// arithmetic).

#include <memory>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/robot_model_wrapper.hpp"

namespace impctl {

struct PayloadParams {
  double mass = 0.0;                                     ///< m [kg]
  Eigen::Vector3d com_E = Eigen::Vector3d::Zero();       ///< c, in E [m]
  Eigen::Matrix3d inertia_E = Eigen::Matrix3d::Zero();   ///< about c, E's axes [kg m^2]

  /// mass >= 0, finite; com finite; inertia symmetric positive semi-definite
  ParamErrors validate(const std::string& prefix) const;
};

class RobotWithPayload final : public RobotModelWrapper {
 public:
  /// Precondition: payload.validate(...) is empty (else std::invalid_argument).
  RobotWithPayload(std::shared_ptr<const RobotModel> base, const PayloadParams& payload);

  const PayloadParams& payload() const noexcept { return payload_; }

 private:
  void add_dynamics(RobotData& data) const noexcept override;

  PayloadParams payload_;
};

/// `arm` carrying `payload` (a RobotWithPayload), or `arm` itself when the payload has neither
/// mass nor inertia. Precondition: payload.validate(...) is empty.
std::shared_ptr<const RobotModel> with_payload(std::shared_ptr<const RobotModel> arm, const PayloadParams& payload);

}  // namespace impctl
