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
