#pragma once
// The task of Fig. 4 for any arm, in 3-D: approach a wall, press, slide along it, leave, return,
// with the orientation held.
//
// From the start pose X_start (the robot at rest there), with n the wall's normal (into it) and
// s the sliding direction (perpendicular to n), each cycle of `period` after `start_time`:
//   first half   p_0 = p_start + d_in n + s v t'      inside the wall, sliding out along s
//   second half  p_0 = p_start + s (L - v t'')          back at the start's depth, returning
// with v = L / (period / 2), d_in = (p_wall - p_start) . n + depth the distance from the start
// to `depth` beyond the wall, t' and t'' the time into each half. Before start_time p_0 rests at
// p_start. The orientation's coordinates are R_start's throughout (held). Along n, p_0 steps
// (as in the planar task; no velocity across the step), or with approach_time > 0 ramps at
// constant speed d_in / approach_time over the first approach_time of each half, in and out: a
// real arm's torque-rate limit (libfranka's 1000 N m/s) does not take a step of the impedance's
// force. For a translational task only the task's components of p_0.

#include <Eigen/Geometry>

#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"
#include "impctl/sim/wall.hpp"

namespace impctl {

struct WallSlideTaskParams {
  Eigen::Vector3d slide_direction = Eigen::Vector3d::UnitY();  ///< s, in W (made perpendicular to n)
  double slide_length = 0.1;   ///< L [m]
  double depth = 0.01;         ///< x_0 beyond the wall plane [m]
  double period = 2.0;         ///< one cycle [s]
  double start_time = 0.1;     ///< rest before the first cycle [s]
  double approach_time = 0.0;  ///< the ramp along n, in and out (0: a step) [s], < period / 2

  ParamErrors validate(const std::string& prefix = "task.") const;
};

class WallSlideTrajectory final : public VirtualTrajectory {
 public:
  /// Precondition: params.validate() empty; the start outside the wall; s not parallel to n
  /// (else std::invalid_argument).
  WallSlideTrajectory(const TaskAxes& axes, const Eigen::Isometry3d& X_start, const WallParams& wall,
                      const WallSlideTaskParams& params);

  int size() const noexcept override { return axes_.size(); }
  void sample(double t, Vector& x0, Vector& xdot0) const noexcept override;

  /// s, unit and perpendicular to n
  const Eigen::Vector3d& slide_direction() const noexcept { return s_; }
  /// d_in [m]
  double inside_distance() const noexcept { return d_in_; }

 private:
  TaskAxes axes_;
  TaskVector x_start_;  ///< the start pose's coordinates (its orientation's, held)
  Eigen::Vector3d p_start_, n_, s_;
  double d_in_;
  WallSlideTaskParams p_;
};

}  // namespace impctl
