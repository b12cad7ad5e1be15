#include "impctl/sim/wall_slide_trajectory.hpp"

#include <cmath>
#include <stdexcept>

namespace impctl {

ParamErrors WallSlideTaskParams::validate(const std::string& prefix) const {
  ParamErrors errors;
  ParamChecker check(errors);
  if (!(slide_direction.allFinite() && slide_direction.norm() > 0.0)) {
    check.fail(prefix + "slide_direction", "(vector)", "must be a finite non-zero vector in W");
  }
  check.nonnegative(prefix + "slide_length", slide_length, "m");
  check.finite(prefix + "depth", depth, "m");
  check.positive(prefix + "period", period, "s");
  check.nonnegative(prefix + "start_time", start_time, "s");
  if (!(approach_time >= 0.0 && approach_time < 0.5 * period)) {
    check.fail(prefix + "approach_time", format_number(approach_time),
               "must be a number in [0, task.period / 2 = " + format_number(0.5 * period) + ") [s]");
  }
  return errors;
}

WallSlideTrajectory::WallSlideTrajectory(const TaskAxes& axes, const Eigen::Isometry3d& X_start, const WallParams& wall,
                                         const WallSlideTaskParams& params)
    : axes_(axes), x_start_(axes.coordinates(X_start)), p_start_(X_start.translation()), n_(wall.normal.normalized()),
      p_(params) {
  // s made perpendicular to n
  const Eigen::Vector3d s = params.slide_direction - params.slide_direction.dot(n_) * n_;
  if (!(s.norm() > 1e-9 * params.slide_direction.norm())) {
    throw std::invalid_argument("task.slide_direction: parallel to wall.normal; it must lie along the wall");
  }
  s_ = s.normalized();
  const double gap = (wall.point - p_start_).dot(n_);
  if (!(gap > 0.0)) {
    throw std::invalid_argument("start.q: the end effector starts " + format_number(-gap) +
                                " m inside the wall; it must start outside (wall.point, wall.normal)");
  }
  d_in_ = gap + params.depth;
}

void WallSlideTrajectory::sample(double t, Vector& x0, Vector& xdot0) const noexcept {
  Eigen::Vector3d p = p_start_, v = Eigen::Vector3d::Zero();
  if (t >= p_.start_time) {  // also false for NaN: rest
    const double half = 0.5 * p_.period;
    const double phase = std::fmod(t - p_.start_time, p_.period);
    const double speed = p_.slide_length / half;
    // along n: the fraction of d_in reached, a step or a ramp over approach_time
    const double ramp = p_.approach_time;
    const double into = phase < half ? phase : phase - half;  // time into this half
    const double reached = ramp > 0.0 && into < ramp ? into / ramp : 1.0;
    const double normal_speed = ramp > 0.0 && into < ramp ? d_in_ / ramp : 0.0;
    if (phase < half) {  // going in, sliding out
      p += reached * d_in_ * n_ + speed * phase * s_;
      v = normal_speed * n_ + speed * s_;
    } else {  // coming out, returning
      p += (1.0 - reached) * d_in_ * n_ + (p_.slide_length - speed * (phase - half)) * s_;
      v = -normal_speed * n_ - speed * s_;
    }
  }
  x0 = x_start_;
  xdot0 = TaskVector::Zero(axes_.size());
  for (int i = 0; i < axes_.size(); ++i) {
    if (axes_.row(i) < 3) {
      x0(i) = p(axes_.row(i));
      xdot0(i) = v(axes_.row(i));
    }
  }
}

}  // namespace impctl
