#pragma once
// The environment of Sec. 5.1: a plane in W modelled as an ideal spring (optionally with
// damping) along its normal, acting only when penetrated, and optionally Coulomb friction along
// the surface (not in the paper: mu = 0 by default).
//
//   d = (p - p_w) . n                penetration, n the unit normal pointing into the wall
//   F_n = max(0, K_e d + B_e ddot)   if d > 0, else 0
//   v_t = v - (v . n) n              the sliding velocity along the surface
//   F_int = F_n n + mu F_n v_t / sqrt(|v_t|^2 + v_s^2)          (on the environment)
//
// The friction is Coulomb's, regularised below the speed v_s (friction_speed) so that the
// integrator sees a continuous force: at |v_t| = v_s it is mu F_n / sqrt(2), at 10 v_s 99.5 %.
// The end effector drags the wall along its motion; the wall holds it back by the opposite.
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
  double friction = 0.0;                              ///< mu, Coulomb's coefficient along the surface
  double friction_speed = 1e-3;                       ///< v_s [m/s], the regularisation

  ParamErrors validate(const std::string& prefix = "wall.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    if (!point.allFinite()) check.fail(prefix + "point", "(vector)", "must be finite [m]");
    if (!normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9) {
      check.fail(prefix + "normal", "(vector)", "must be a finite unit vector");
    }
    check.positive(prefix + "stiffness", stiffness, "N/m");
    check.nonnegative(prefix + "damping", damping, "N s/m");
    check.nonnegative(prefix + "friction", friction, "");
    check.positive(prefix + "friction_speed", friction_speed, "m/s");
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
    const double normal_speed = v_WE.dot(p_.normal);
    const double magnitude = p_.stiffness * d + p_.damping * normal_speed;
    if (!(magnitude > 0.0)) return Eigen::Vector3d::Zero();  // a wall only pushes
    return magnitude * p_.normal + friction(magnitude, v_WE);
  }
  /// the friction the end effector exerts on the wall along its surface [N], in W, when it
  /// presses with the normal force F_n >= 0 [N] moving at v_WE [m/s]:
  ///   mu F_n v_t / sqrt(|v_t|^2 + v_s^2),  v_t = v - (v . n) n
  /// (the MuJoCo plant applies the same law at E; its header says why)
  Eigen::Vector3d friction(double normal_force, const Eigen::Vector3d& v_WE) const noexcept {
    if (!(p_.friction > 0.0) || !(normal_force > 0.0)) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d v_t = v_WE - v_WE.dot(p_.normal) * p_.normal;
    return (p_.friction * normal_force / std::sqrt(v_t.squaredNorm() + p_.friction_speed * p_.friction_speed)) * v_t;
  }

 private:
  WallParams p_;
};

}  // namespace impctl
