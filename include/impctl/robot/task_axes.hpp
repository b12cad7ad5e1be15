#pragma once
// Which components of the end effector's spatial motion a task controls.
//
// The six axes are those of V_WE = [v; w]: x, y, z (translation along W's axes) and rx, ry, rz
// (rotation about them). A task is an ordered selection of them: the paper's planar task is
// {x, y}, a 3-D contact task {x, y, z}, a full 6-D task all six. J_task = S J_WE and
// Jdot_qdot_task = S Jdot_qdot_WE, with S the selection's rows of the 6 x 6 identity.
//
// Coordinates of a pose. A task's translational coordinates are the selected components of
// p_WE [m]. Its rotational ones (a task takes all three of rx, ry, rz or none) are the rotation
// vector phi = log(R_WE) [rad] (so3.hpp): a label of the orientation, never added or
// subtracted component-wise. Every difference and every step goes through the group:
//
//   a (-) b = [p_a - p_b;  log(exp(phi_a) exp(phi_b)^T)]     the error, in W (|rotation| <= pi)
//   x (+) d = [p + d_p;    log(exp(d_phi) exp(phi))]         a step d in W's tangent space
//
// so that an error through pi, or a coordinate label jumping from +pi to -pi, changes nothing
// physical. d/dt of a pose in these terms is the task's part of V_WE = [v; w] (w in W).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "impctl/robot/joint_space.hpp"

namespace impctl {

enum class TaskAxis : std::uint8_t { kX = 0, kY, kZ, kRx, kRy, kRz };

constexpr const char* task_axis_name(TaskAxis a) {
  constexpr std::array<const char*, 6> names{"x", "y", "z", "rx", "ry", "rz"};
  return names[static_cast<int>(a)];
}

/// Task-space vectors and Jacobians: at most 6 rows.
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;

class TaskAxes {
 public:
  /// {x, y}: the paper's planar task
  static TaskAxes planar_xy() { return TaskAxes({TaskAxis::kX, TaskAxis::kY}); }
  /// {x, y, z}
  static TaskAxes translation() { return TaskAxes({TaskAxis::kX, TaskAxis::kY, TaskAxis::kZ}); }
  static TaskAxes all() {
    return TaskAxes({TaskAxis::kX, TaskAxis::kY, TaskAxis::kZ, TaskAxis::kRx, TaskAxis::kRy, TaskAxis::kRz});
  }
  /// "x,y" or "x,y,z,rx,ry,rz": each axis at most once, in any order; nullopt if not that
  static std::optional<TaskAxes> parse(std::string_view text);

  /// m, 0 to 6 (written so that the compiler sees the bound: GCC 12 otherwise warns that a
  /// copy of a task vector may overflow)
  int size() const noexcept { return size_ < 0 ? 0 : (size_ > 6 ? 6 : size_); }
  TaskAxis axis(int i) const noexcept { return axes_[static_cast<std::size_t>(i)]; }
  /// the row of V_WE that task coordinate i is
  int row(int i) const noexcept { return static_cast<int>(axes_[static_cast<std::size_t>(i)]); }
  bool translational_only() const noexcept;
  /// the task includes rx, ry and rz (the orientation on SO(3))
  bool has_orientation() const noexcept;
  /// empty if the controllers take this task; else why not ("rx without ry and rz: ...")
  std::string unsupported_reason() const;

  /// the pose's coordinates: p_WE's and log(R_WE)'s selected components [m, rad]
  TaskVector coordinates(const Eigen::Isometry3d& X_WE) const noexcept;
  /// a (-) b (above): the error of pose a from pose b, in W [m, rad]
  TaskVector difference(const TaskVector& a, const TaskVector& b) const noexcept;
  /// x (+) delta (above)
  TaskVector retract(const TaskVector& x, const TaskVector& delta) const noexcept;
  /// exp(phi) of x's rotational coordinates; the identity for a translational task
  Eigen::Matrix3d rotation(const TaskVector& x) const noexcept;
  /// `rest` with the task's translational coordinates replaced by x's [m]
  Eigen::Vector3d position(const TaskVector& x, const Eigen::Vector3d& rest) const noexcept;
  /// "x,y"
  std::string to_string() const;

  /// S V: the selected components of a spatial vector
  TaskVector select(const SpatialVector& v) const noexcept {
    TaskVector out(size());
    for (int i = 0; i < size(); ++i) out(i) = v(row(i));
    return out;
  }
  /// S p: the selected components of a position (translational tasks only)
  TaskVector select_position(const Eigen::Vector3d& p) const noexcept {
    TaskVector out(size());
    for (int i = 0; i < size(); ++i) out(i) = row(i) < 3 ? p(row(i)) : 0.0;
    return out;
  }
  /// S J: the selected rows of a spatial Jacobian
  TaskJacobian select_rows(const SpatialJacobian& j) const noexcept {
    TaskJacobian out(size(), j.cols());
    for (int i = 0; i < size(); ++i) out.row(i) = j.row(row(i));
    return out;
  }

  friend bool operator==(const TaskAxes& a, const TaskAxes& b) noexcept {
    return a.size_ == b.size_ && a.axes_ == b.axes_;
  }

 private:
  template <std::size_t N>
  explicit TaskAxes(const TaskAxis (&axes)[N]) : size_(static_cast<int>(N)) {
    for (std::size_t i = 0; i < N; ++i) axes_[i] = axes[i];
  }
  TaskAxes() = default;
  std::array<TaskAxis, 6> axes_{};
  int size_ = 0;
};

}  // namespace impctl
