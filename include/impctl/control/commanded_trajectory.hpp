#pragma once
// A virtual trajectory commanded from outside, cycle by cycle: on a robot, x_0 comes from a
// planner, a teleoperation device or a ROS 2 reference interface (a chained controller), not from
// a function of time. The caller sets x_0 and xdot_0 before each update(); the controller reads
// them, held, whatever the time it asks for (IM-IC's prediction at t + Delta t included).
//
// Task coordinates (task_axes.hpp): positions in m; a rotational coordinate is the rotation
// vector's component in W [rad], as TaskAxes::coordinates gives it for a pose.
//
// Model/Data: unlike the trajectories that are functions of time, this one changes while a run
// goes, so a controller made on it serves one run (one thread) at a time: make one controller per
// commanded trajectory. set() is real-time safe (fixed capacity: no heap).

#include "impctl/control/virtual_trajectory.hpp"

namespace impctl {

class CommandedTrajectory final : public VirtualTrajectory {
 public:
  /// holds x0 (its size is the task's, 1 to 6) at rest (xdot0 = 0)
  explicit CommandedTrajectory(const Vector& x0) : x0_(x0), xdot0_(Vector::Zero(x0.size())) {}
  int size() const noexcept override { return static_cast<int>(x0_.size()); }

  /// The next cycles' x_0 [m, rad] and xdot_0 [m/s, rad/s]. Precondition: both of size().
  void set(const Vector& x0, const Vector& xdot0) noexcept {
    x0_ = x0;
    xdot0_ = xdot0;
  }
  const Vector& x0() const noexcept { return x0_; }
  const Vector& xdot0() const noexcept { return xdot0_; }

  void sample(double, Vector& x0, Vector& xdot0) const noexcept override {
    x0 = x0_;
    xdot0 = xdot0_;
  }

 private:
  Vector x0_, xdot0_;
};

}  // namespace impctl
