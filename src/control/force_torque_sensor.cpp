#include "impctl/control/force_torque_sensor.hpp"

#include <cmath>

namespace impctl {

ParamErrors ForceTorqueSensorParams::validate(const std::string& prefix) const {
  ParamErrors errors;
  ParamChecker check(errors);
  const Eigen::Matrix3d& r = X_ES.linear();
  if (!(X_ES.matrix().allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
        r.determinant() > 0.0)) {
    check.fail(prefix + "mount", "not a rigid transform", "must be a rotation and a translation");
  }
  if (sign != 1 && sign != -1) check.fail(prefix + "sign", std::to_string(sign), "must be +1 or -1");
  check.nonnegative(prefix + "tool_mass", tool_mass, "kg");
  if (!tool_com_S.allFinite()) check.fail(prefix + "tool_com", "a non-finite vector", "must be three finite numbers [m]");
  return errors;
}

PayloadParams ForceTorqueSensorParams::tool_payload() const {
  PayloadParams p;
  p.mass = tool_mass;
  p.com_E = X_ES * tool_com_S;
  return p;
}

namespace {

// [R_WS^T m g_W; c_S x R_WS^T m g_W]
SpatialVector gravity_at_S(const Eigen::Matrix3d& R_WS, double mass, const Eigen::Vector3d& com_S,
                           const Eigen::Vector3d& g_W) noexcept {
  SpatialVector w;
  w.head<3>() = R_WS.transpose() * (mass * g_W);
  w.tail<3>() = com_S.cross(w.head<3>());
  return w;
}

}  // namespace

SpatialVector ForceTorqueSensor::tool_gravity_S(const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& g_W) const noexcept {
  return gravity_at_S((X_WE * p_.X_ES).linear(), p_.tool_mass, p_.tool_com_S, g_W);
}

void ForceTorqueSensor::tare(const SpatialVector& reading_S, const Eigen::Isometry3d& X_WE,
                             const Eigen::Vector3d& g_W) noexcept {
  // b = sign w_S - gravity_S
  offset_ = static_cast<double>(p_.sign) * reading_S - tool_gravity_S(X_WE, g_W);
}

SpatialVector ForceTorqueSensor::contact_wrench_W(const SpatialVector& reading_S, const Eigen::Isometry3d& X_WE,
                                                  const Eigen::Vector3d& g_W) const noexcept {
  const Eigen::Isometry3d X_WS = X_WE * p_.X_ES;
  // the environment's wrench on the tool, at S: sign w_S - b - gravity_S, in W's axes
  const SpatialVector env_S = static_cast<double>(p_.sign) * reading_S - offset_ - tool_gravity_S(X_WE, g_W);
  const Eigen::Vector3d f_env_W = X_WS.linear() * env_S.head<3>();
  const Eigen::Vector3d n_env_at_S_W = X_WS.linear() * env_S.tail<3>();
  // moved to E: n_E = n_S + (p_WS - p_WE) x f;  F_int = -(environment's wrench)
  SpatialVector F_int_W;
  F_int_W.head<3>() = -f_env_W;
  F_int_W.tail<3>() = -(n_env_at_S_W + (X_WS.translation() - X_WE.translation()).cross(f_env_W));
  return F_int_W;
}

SpatialVector ForceTorqueSensor::reading_S(const ForceTorqueSensorParams& mount, double tool_mass,
                                           const Eigen::Vector3d& tool_com_S, const SpatialVector& F_int_W,
                                           const Eigen::Isometry3d& X_WE, const Eigen::Vector3d& g_W,
                                           const SpatialVector& offset_S) noexcept {
  const Eigen::Isometry3d X_WS = X_WE * mount.X_ES;
  const Eigen::Matrix3d R_SW = X_WS.linear().transpose();
  // the environment's wrench on the tool, -F_int, moved from E to S: n_S = n_E + (p_WE - p_WS) x f
  const Eigen::Vector3d f_env_W = -F_int_W.head<3>();
  const Eigen::Vector3d n_env_at_S_W = -F_int_W.tail<3>() + (X_WE.translation() - X_WS.translation()).cross(f_env_W);
  SpatialVector load_S = gravity_at_S(X_WS.linear(), tool_mass, tool_com_S, g_W);
  load_S.head<3>() += R_SW * f_env_W;
  load_S.tail<3>() += R_SW * n_env_at_S_W;
  // sign w_S - b = load  =>  w_S = sign (load + b)
  return static_cast<double>(mount.sign) * (load_S + offset_S);
}

}  // namespace impctl
