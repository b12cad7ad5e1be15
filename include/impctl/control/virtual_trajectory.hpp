#pragma once
// The virtual trajectory x_0(t), xdot_0(t) of the impedance (Eqs. 2, 4, 16).

#include <Eigen/Core>
#include <cmath>

#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

/// x_0(t) and xdot_0(t) in task coordinates (task_axes.hpp), size() of them.
class VirtualTrajectory {
 public:
  using Vector = TaskVector;
  virtual ~VirtualTrajectory() = default;
  /// the task's size m
  virtual int size() const noexcept = 0;
  /// x_0(t) [m] and xdot_0(t) [m/s], each resized to size(). Real-time safe: yes.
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

/// In the planar task's coordinates (x, y): x is the wall normal's, y the sliding direction's.
class ContactTaskTrajectory final : public VirtualTrajectory {
 public:
  explicit ContactTaskTrajectory(const ContactTaskParams& p) : p_(p) {}
  const ContactTaskParams& params() const noexcept { return p_; }
  int size() const noexcept override { return 2; }

  void sample(double t, Vector& x0, Vector& xdot0) const noexcept override {
    if (!(t >= p_.start_time)) {  // also catches NaN
      x0 = Eigen::Vector2d(p_.x_outside, p_.y_low);
      xdot0 = Eigen::Vector2d::Zero();
      return;
    }
    const double half = 0.5 * p_.period;
    const double phase = std::fmod(t - p_.start_time, p_.period);
    const double speed = (p_.y_high - p_.y_low) / half;
    if (phase < half) {  // inside the wall, moving up
      x0 = Eigen::Vector2d(p_.x_inside, p_.y_low + speed * phase);
      xdot0 = Eigen::Vector2d(0.0, speed);
    } else {  // outside, moving down
      x0 = Eigen::Vector2d(p_.x_outside, p_.y_high - speed * (phase - half));
      xdot0 = Eigen::Vector2d(0.0, -speed);
    }
  }

 private:
  ContactTaskParams p_;
};

/// A constant x_0 (regulation).
class ConstantTrajectory final : public VirtualTrajectory {
 public:
  explicit ConstantTrajectory(const Vector& x0) : x0_(x0) {}
  int size() const noexcept override { return static_cast<int>(x0_.size()); }
  void sample(double, Vector& x0, Vector& xdot0) const noexcept override {
    x0 = x0_;
    xdot0.setZero(x0_.size());
  }

 private:
  Vector x0_;
};

}  // namespace impctl
