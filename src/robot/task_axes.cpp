#include "impctl/robot/task_axes.hpp"

#include "impctl/robot/so3.hpp"

namespace impctl {

std::optional<TaskAxes> TaskAxes::parse(std::string_view text) {
  TaskAxes out;
  bool seen[6] = {false, false, false, false, false, false};
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view word = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    int found = -1;
    for (int a = 0; a < 6; ++a) {
      if (word == task_axis_name(static_cast<TaskAxis>(a))) found = a;
    }
    if (found < 0 || seen[found] || out.size_ == 6) return std::nullopt;
    seen[found] = true;
    out.axes_[static_cast<std::size_t>(out.size_++)] = static_cast<TaskAxis>(found);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

bool TaskAxes::translational_only() const noexcept {
  for (int i = 0; i < size_; ++i) {
    if (row(i) >= 3) return false;
  }
  return true;
}

bool TaskAxes::has_orientation() const noexcept {
  int rotational = 0;
  for (int i = 0; i < size(); ++i) rotational += row(i) >= 3 ? 1 : 0;
  return rotational == 3;
}

std::string TaskAxes::unsupported_reason() const {
  if (size() == 0) return "no axes";
  if (translational_only() || has_orientation()) return {};
  return to_string() + ": a task takes all three rotational axes (rx, ry, rz) or none (the orientation on SO(3))";
}

namespace {
// the rotation vector among x's coordinates (zero where the task has none)
Eigen::Vector3d rotation_vector(const TaskAxes& axes, const TaskVector& x) noexcept {
  Eigen::Vector3d phi = Eigen::Vector3d::Zero();
  for (int i = 0; i < axes.size(); ++i) {
    if (axes.row(i) >= 3) phi(axes.row(i) - 3) = x(i);
  }
  return phi;
}
void set_rotation_vector(const TaskAxes& axes, const Eigen::Vector3d& phi, TaskVector& x) noexcept {
  for (int i = 0; i < axes.size(); ++i) {
    if (axes.row(i) >= 3) x(i) = phi(axes.row(i) - 3);
  }
}
}  // namespace

TaskVector TaskAxes::coordinates(const Eigen::Isometry3d& X_WE) const noexcept {
  TaskVector x = select_position(X_WE.translation());
  if (has_orientation()) set_rotation_vector(*this, so3_log(X_WE.linear()), x);
  return x;
}

TaskVector TaskAxes::difference(const TaskVector& a, const TaskVector& b) const noexcept {
  // [p_a - p_b; log(exp(phi_a) exp(phi_b)^T)]
  TaskVector d = a - b;
  if (has_orientation()) {
    set_rotation_vector(*this, rotation_error(so3_exp(rotation_vector(*this, a)), so3_exp(rotation_vector(*this, b))), d);
  }
  return d;
}

TaskVector TaskAxes::retract(const TaskVector& x, const TaskVector& delta) const noexcept {
  // [p + d_p; log(exp(d_phi) exp(phi))]
  TaskVector out = x + delta;
  if (has_orientation()) {
    set_rotation_vector(*this, so3_log(so3_exp(rotation_vector(*this, delta)) * so3_exp(rotation_vector(*this, x))), out);
  }
  return out;
}

Eigen::Matrix3d TaskAxes::rotation(const TaskVector& x) const noexcept {
  return has_orientation() ? so3_exp(rotation_vector(*this, x)) : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d TaskAxes::position(const TaskVector& x, const Eigen::Vector3d& rest) const noexcept {
  Eigen::Vector3d p = rest;
  for (int i = 0; i < size(); ++i) {
    if (row(i) < 3) p(row(i)) = x(i);
  }
  return p;
}

std::string TaskAxes::to_string() const {
  std::string s;
  for (int i = 0; i < size_; ++i) {
    if (i > 0) s += ',';
    s += task_axis_name(axis(i));
  }
  return s;
}

}  // namespace impctl
