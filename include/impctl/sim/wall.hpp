#pragma once
// The environment of Sec. 5.1: a plane in W modelled as an ideal spring (optionally with
// damping) along its normal, acting only when penetrated.
//
//   d = (p - p_w) . n                penetration, n the unit normal pointing into the wall
//   F_int = max(0, K_e d + B_e ddot) n   if d > 0, else 0        (on the environment)
//
// p is the end effector's origin p_WE [m]; F_int is a force at it, in W [N].

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "impctl/param_error.hpp"

namespace impctl {

struct WallParams {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< a point of the plane, in W [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< unit normal into the wall, in W
  double stiffness = 1e5;                             ///< K_e [N/m]
  double damping = 0.0;                               ///< B_e [N s/m]

  ParamErrors validate(const std::string& prefix = "wall.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    if (!point.allFinite()) check.fail(prefix + "point", "(vector)", "must be finite [m]");
    if (!normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9) {
      check.fail(prefix + "normal", "(vector)", "must be a finite unit vector");
    }
    check.positive(prefix + "stiffness", stiffness, "N/m");
    check.nonnegative(prefix + "damping", damping, "N s/m");
    return errors;
  }
};

class Wall {
 public:
  explicit Wall(const WallParams& p) : p_(p) {}
  const WallParams& params() const noexcept { return p_; }

  /// d [m]
  double penetration(const Eigen::Vector3d& p_WE) const noexcept { return (p_WE - p_.point).dot(p_.normal); }
  bool in_contact(const Eigen::Vector3d& p_WE) const noexcept { return penetration(p_WE) > 0.0; }

  /// F_int_W, the force the end effector exerts on the wall [N], from its position and velocity in W
  Eigen::Vector3d force(const Eigen::Vector3d& p_WE, const Eigen::Vector3d& v_WE) const noexcept {
    const double d = penetration(p_WE);
    if (!(d > 0.0)) return Eigen::Vector3d::Zero();
    const double magnitude = p_.stiffness * d + p_.damping * v_WE.dot(p_.normal);
    return magnitude > 0.0 ? Eigen::Vector3d(magnitude * p_.normal) : Eigen::Vector3d::Zero();  // a wall only pushes
  }

 private:
  WallParams p_;
};

}  // namespace impctl
