#pragma once
// A wrist force/torque sensor between the flange and the tool, and F_int from its reading: the
// frame and sign conventions, tool gravity compensation and taring.
//
// Frames: E, the end effector (the model's tip); S, the sensor, fixed to E by X_ES (its mount);
// W, the world. A reading w_S = [f_S; n_S] [N, N m] is, with sign = +1, the wrench the tool
// side exerts on the sensor, at S's origin, in S's axes (the load on the sensor, as ATI and
// most sensors report it); sign = -1 for a sensor reporting the wrench it exerts on the tool.
// Readings also carry an offset b (temperature, mounting preload), which taring removes.
//
// The tool (mass m, centre of mass c_S in S) between the sensor and the contact, at rest or
// moving slowly (its own acceleration's force neglected):
//   sign w_S - b = gravity_S + contact_S, where
//   gravity_S = [R_WS^T m g_W;  c_S x R_WS^T m g_W]                the tool's weight, at S
//   contact_S = the environment's wrench on the tool, moved to S
// and F_int_W, what impctl's controllers take (the wrench the end effector exerts on the
// environment, at E's origin, in W: robot_data.hpp), is minus the environment's wrench moved to E:
//   f_env,W = R_WS (f_S' - f_grav,S),  n_env,S = R_WS (n_S' - n_grav,S)     (w_S' = sign w_S - b)
//   F_int_W = -[f_env,W;  n_env,S + (p_WS - p_WE) x f_env,W]
//
// Taring: at rest and out of contact, b = sign w_S - gravity_S at the pose of the reading; from
// then on the tool's weight is compensated at every pose. With the tool's mass unknown (m = 0)
// taring removes the weight at the taring pose only, and a turn of the wrist shows as force.
//
// Real-time safe: yes (fixed-size types; compensate() and tare() allocate nothing).

#include <Eigen/Geometry>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/joint_space.hpp"
#include "impctl/robot/payload.hpp"

namespace impctl {

struct ForceTorqueSensorParams {
  Eigen::Isometry3d X_ES = Eigen::Isometry3d::Identity();  ///< the sensor's mount on E
  int sign = +1;          ///< +1: the reading is the load on the sensor; -1: its opposite
  double tool_mass = 0.0;                                     ///< m [kg], as the controller believes
  Eigen::Vector3d tool_com_S = Eigen::Vector3d::Zero();       ///< c_S [m]

  /// X_ES a rigid transform, sign +1 or -1, tool_mass >= 0, tool_com_S finite
  ParamErrors validate(const std::string& prefix) const;
  /// the tool as a payload on E (its inertia not known to the sensor: zero)
  PayloadParams tool_payload() const;
};

class ForceTorqueSensor {
 public:
  /// Precondition: params.validate(...) is empty. The offset starts at zero (not tared).
  explicit ForceTorqueSensor(const ForceTorqueSensorParams& params) : p_(params) {}

  const ForceTorqueSensorParams& params() const noexcept { return p_; }
  const SpatialVector& offset() const noexcept { return offset_; }

  /// gravity_S: what the tool's weight makes the sensor read at the pose X_WE (g_W in W) [N, N m]
  SpatialVector tool_gravity_S(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& g_W) const noexcept;

  /// b = sign w_S - gravity_S: call at rest, out of contact. Real-time safe: yes.
  void tare(const SpatialVector& reading_S, const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& g_W) noexcept;

  /// F_int_W = [f; n] at E, in W, from a reading at the pose X_WE (above). Real-time safe: yes.
  SpatialVector contact_wrench_W(const SpatialVector& reading_S, const Eigen::Isometry3d& X_WE,
                                 const Eigen::Vector3d& g_W) const noexcept;

  /// The forward model: what a sensor with this mount, sign and offset `offset_S` reads when
  /// the end effector exerts F_int_W on the environment and a tool of `tool_mass` at
  /// `tool_com_S` hangs on it (the simulation's sensor; the true tool may differ from the
  /// believed one).
  static SpatialVector reading_S(const ForceTorqueSensorParams& mount, double tool_mass,
                                 const Eigen::Vector3d& tool_com_S, const SpatialVector& F_int_W,
                                 const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& g_W,
                                 const SpatialVector& offset_S) noexcept;

 private:
  ForceTorqueSensorParams p_;
  SpatialVector offset_ = SpatialVector::Zero();
};

}  // namespace impctl
