#pragma once
// The end effector's inertia as the task sees it (Khatib's operational-space inertia):
//
//   Lambda = (J_task H^-1 J_task^T)^-1      [kg for translation, kg m^2 for rotation]
//
// the mass that a force along a task axis meets, what DB-IC reshapes to the desired M. Its
// eigenvectors are the principal axes: the end effector is heaviest along the first (largest
// eigenvalue). Real-time safe: yes (fixed-capacity types, no allocation).


#include "impctl/robot/robot_data.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct TaskSpaceInertia {
  TaskMatrix lambda;             ///< Lambda, size m x m (m task axes)
  TaskVector principal_values;   ///< Lambda's eigenvalues, largest first
  TaskMatrix principal_axes;     ///< the matching unit eigenvectors, as columns, in task coordinates
  /// J_task H^-1 J_task^T's smallest over largest eigenvalue: 0 at a singular pose, where the
  /// inertia along some task axis is unbounded (then lambda is not finite)
  double inverse_condition = 0.0;
};

/// Preconditions: data.dynamics_valid (H is for data.q); axes not wider than the robot can move.
TaskSpaceInertia task_space_inertia(const RobotData& data, const TaskAxes& axes) noexcept;

}  // namespace impctl
