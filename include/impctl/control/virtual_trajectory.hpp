#pragma once
// The virtual trajectory x_0(t), xdot_0(t) of the impedance (Eqs. 2, 4, 16).

#include <Eigen/Core>
#include <cmath>

#include "impctl/param_error.hpp"

namespace impctl {

template <int N>
class VirtualTrajectory {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  virtual ~VirtualTrajectory() = default;
  /// x_0(t) [m] and xdot_0(t) [m/s]. Real-time safe: yes.
  virtual void sample(double t, Vector& x0, Vector& xdot0) const noexcept = 0;
};

/// The planar task of Fig. 4. Along the wall normal (x), x_0 holds `x_inside` (inside the wall)
/// for the first half of each cycle and `x_outside` for the second; along y it moves at constant
/// speed from `y_low` to `y_high` in the first half and back in the second. Before `start_time`
/// it rests at (x_outside, y_low): the robot starts there, at rest. The x step has no velocity
/// (xdot_0 = 0 across it: a step's derivative would be an impulse).
///
///   stages (Sec. 5.1): approach and contact at each cycle start, sliding up in contact, leaving
///   at half cycle, returning down in free space.
struct ContactTaskParams {
  double x_outside = 0.45;  ///< [m]
  double x_inside = 0.505;  ///< [m]
  double y_low = 0.0;       ///< [m]
  double y_high = 0.2;      ///< [m]
  double period = 2.0;      ///< one cycle [s]
  double start_time = 0.1;  ///< rest before the first cycle [s]

  ParamErrors validate(const std::string& prefix = "task.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.finite(prefix + "x_outside", x_outside, "m");
    check.finite(prefix + "x_inside", x_inside, "m");
    check.finite(prefix + "y_low", y_low, "m");
    check.finite(prefix + "y_high", y_high, "m");
    check.positive(prefix + "period", period, "s");
    check.nonnegative(prefix + "start_time", start_time, "s");
    return errors;
  }
};

class ContactTaskTrajectory final : public VirtualTrajectory<2> {
 public:
  explicit ContactTaskTrajectory(const ContactTaskParams& p) : p_(p) {}
  const ContactTaskParams& params() const noexcept { return p_; }

  void sample(double t, Vector& x0, Vector& xdot0) const noexcept override {
    if (!(t >= p_.start_time)) {  // also catches NaN
      x0 = Vector(p_.x_outside, p_.y_low);
      xdot0.setZero();
      return;
    }
    const double half = 0.5 * p_.period;
    const double phase = std::fmod(t - p_.start_time, p_.period);
    const double speed = (p_.y_high - p_.y_low) / half;
    if (phase < half) {  // inside the wall, moving up
      x0 = Vector(p_.x_inside, p_.y_low + speed * phase);
      xdot0 = Vector(0.0, speed);
    } else {  // outside, moving down
      x0 = Vector(p_.x_outside, p_.y_high - speed * (phase - half));
      xdot0 = Vector(0.0, -speed);
    }
  }

 private:
  ContactTaskParams p_;
};

/// A constant x_0 (regulation).
template <int N>
class ConstantTrajectory final : public VirtualTrajectory<N> {
 public:
  using Vector = typename VirtualTrajectory<N>::Vector;
  explicit ConstantTrajectory(const Vector& x0) : x0_(x0) {}
  void sample(double, Vector& x0, Vector& xdot0) const noexcept override {
    x0 = x0_;
    xdot0.setZero();
  }

 private:
  Vector x0_;
};

}  // namespace impctl
