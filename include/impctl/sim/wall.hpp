#pragma once
// The environment of Sec. 5.1: a wall modelled as an ideal spring (optionally with damping)
// along its normal, acting only when penetrated.
//
//   d = (x - p_w) . n                penetration, n the unit normal pointing into the wall
//   F_int = max(0, K_e d + B_e ddot) n   if d > 0, else 0        (on the environment)

#include <Eigen/Core>
#include <string>

#include "impctl/param_error.hpp"

namespace impctl {

template <int N>
struct WallParams {
  using Vector = Eigen::Matrix<double, N, 1>;
  Vector point = Vector::Zero();   ///< a point of the wall surface [m]
  Vector normal = Vector::UnitX(); ///< unit normal into the wall
  double stiffness = 1e5;          ///< K_e [N/m]
  double damping = 0.0;            ///< B_e [N s/m]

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

template <int N>
class Wall {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  explicit Wall(const WallParams<N>& p) : p_(p) {}
  const WallParams<N>& params() const noexcept { return p_; }

  double penetration(const Vector& x) const noexcept { return (x - p_.point).dot(p_.normal); }
  bool in_contact(const Vector& x) const noexcept { return penetration(x) > 0.0; }

  /// F_int, the force the end effector exerts on the wall [N]
  Vector force(const Vector& x, const Vector& xdot) const noexcept {
    const double d = penetration(x);
    if (!(d > 0.0)) return Vector::Zero();
    const double magnitude = p_.stiffness * d + p_.damping * xdot.dot(p_.normal);
    return magnitude > 0.0 ? Vector(magnitude * p_.normal) : Vector::Zero();  // a wall only pushes
  }

 private:
  WallParams<N> p_;
};

}  // namespace impctl
