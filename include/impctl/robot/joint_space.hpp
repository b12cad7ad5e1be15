#pragma once
// Joint-space and spatial types sized at run time up to a fixed capacity.
//
// A robot's joint count n is known when its model is loaded, not when impctl is compiled. The
// types below are Eigen's fixed-capacity dynamic matrices: their storage is inline (no heap, ever)
// and holds up to kMaxJoints joints, so a RobotData or a controller sized for n joints allocates
// nothing when it is made and nothing when it runs.
//
// kMaxJoints = 12 covers the arms impctl is for (6 and 7 joints) with room for a few more (a
// linear axis under a 7-joint arm, a redundant 8- or 9-joint arm, a torso). A RobotData is then
// about 3 KB. A model with more joints is refused when it is loaded, naming the count.
//
// Spatial vectors put the linear part first: V = [v; w] (m/s; rad/s), F = [f; tau] (N; N m), as
// KDL and Pinocchio do (MuJoCo's mj_jac* fill the two halves separately). docs/robots.md gives
// the frame names.

#include <Eigen/Core>

namespace impctl {

inline constexpr int kMaxJoints = 12;

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, kMaxJoints>;
/// 6 x n: a spatial velocity from joint velocities, V = J qdot
using SpatialJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
using SpatialVector = Eigen::Matrix<double, 6, 1>;

}  // namespace impctl
