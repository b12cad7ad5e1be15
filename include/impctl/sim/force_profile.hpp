#pragma once
// A state-independent interaction force F_int(t), on the environment: the case of the paper's
// 1-D analysis (Sec. 3.1: "as may occur when the interaction force is externally controlled by
// a human or other mechanism"). The simulation adds it to the wall's force.

#include <Eigen/Core>

#include "impctl/robot/task_axes.hpp"

namespace impctl {

/// In the task's coordinates (task_axes.hpp).
class ForceProfile {
 public:
  using Vector = TaskVector;
  virtual ~ForceProfile() = default;
  /// F_int(t) [N], on the environment. Real-time safe: yes.
  virtual Vector at(double t) const noexcept = 0;
};

/// F_int = value from `onset` on, zero before.
class StepForce final : public ForceProfile {
 public:
  StepForce(const Vector& value, double onset) : value_(value), onset_(onset) {}
  Vector at(double t) const noexcept override { return t >= onset_ ? value_ : Vector(Vector::Zero(value_.size())); }

 private:
  Vector value_;
  double onset_;
};

}  // namespace impctl
