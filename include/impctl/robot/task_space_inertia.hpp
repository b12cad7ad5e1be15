#pragma once
// The end effector's inertia as the task sees it (Khatib's operational-space inertia):
//
//   Lambda = (J_task H^-1 J_task^T)^-1      [kg for translation, kg m^2 for rotation]
//
// the mass that a force along a task axis meets, what DB-IC reshapes to the desired M. Its
// eigenvectors are the principal axes: the end effector is heaviest along the first (largest
// eigenvalue). Real-time safe: yes (fixed-capacity types, no allocation).


#include <limits>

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

/// How well the arm moves along task axis `axis` at data's pose: the norm of J_WE's row for the
/// axis over the Frobenius norm of J_WE's rows of the same kind (translation x, y, z or rotation
/// rx, ry, rz). 0 where no joint moves the end effector along it (a planar arm along z, an
/// arm at a singular pose along the lost direction); rounding leaves about 1e-16 there, which
/// would make its apparent mass 1e31 kg. Precondition: data.kinematics_valid.
double axis_mobility(const RobotData& data, TaskAxis axis) noexcept;
/// the arm is taken to have no mobility along an axis below this axis_mobility
inline constexpr double kMinAxisMobility = 1e-9;

/// H's smallest LDL^T pivot over its largest: 0 (or less) when H is singular, as when a joint's
/// links have neither mass nor inertia (nor an armature). Precondition: data.dynamics_valid.
double inertia_pivot_ratio(const RobotData& data) noexcept;
/// H is taken to be singular below this ratio (a massless link's pivot is rounding, ~1e-17)
inline constexpr double kMinInertiaPivotRatio = 1e-12;


/// The apparent mass along one direction e of V_WE = [v; w] (unit, and a translation in W or a
/// rotation about an axis of W, not a mix): what a force (a torque) along e meets,
///
///   m_e = 1 / (e^T J_WE H^-1 J_WE^T e)     [kg, or kg m^2]
///
/// For e a task axis it is Lambda of that one-axis task (task_space_inertia). NaN where H is
/// singular (inertia_pivot_ratio below kMinInertiaPivotRatio) or where the arm barely moves along
/// e: |J_WE^T e| over the Frobenius norm of J_WE's rows of e's kind below kMinAxisMobility (as
/// axis_mobility; rounding would give 1e31 kg there). Preconditions: data.dynamics_valid.
double apparent_mass(const RobotData& data, const SpatialVector& direction) noexcept;
/// e for a task axis: the unit vector of its row of V_WE
SpatialVector axis_direction(TaskAxis axis) noexcept;

/// The least, the largest and the geometric mean of apparent masses (NaN ones skipped): over the
/// configurations of a region or the samples of a run, in constant memory.
struct ApparentMassRange {
  double min = std::numeric_limits<double>::infinity();  ///< [kg or kg m^2]
  double max = 0.0;
  double log_sum = 0.0;  ///< sum of ln m over the counted
  long count = 0;        ///< the masses counted (not NaN, positive)
  /// counts m unless it is NaN, infinite or not positive; true if counted
  bool add(double m) noexcept;
  /// exp(mean ln m): the geometric mean of every mass counted; NaN when none
  double geometric_mean() const noexcept;
  /// sqrt(min max): the geometric mean of the extremes, the centre of [min, max] in log; NaN when none
  double extremes_geometric_mean() const noexcept;
};

}  // namespace impctl
