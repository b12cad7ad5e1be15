#include "impctl/robot/task_axes.hpp"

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

std::string TaskAxes::to_string() const {
  std::string s;
  for (int i = 0; i < size_; ++i) {
    if (i > 0) s += ',';
    s += task_axis_name(axis(i));
  }
  return s;
}

}  // namespace impctl
