#pragma once
// One interface for the three impedance controllers (DB-IC, PB-IC, IM-IC) and the guard that
// wraps any of them.
//
// Params, Model and Data: a controller is made from validated parameters and is constant
// afterwards (its robot model is the controller's belief about the robot, not the plant); what
// changes from cycle to cycle lives in a ControllerData, made by make_data(). One controller
// therefore serves any number of runs at once, each with its own data (threads).
//
// Real-time path: reset() and update() allocate nothing, throw nothing, print nothing, read no
// clock (the caller passes t).

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

#include "impctl/control/controller_data.hpp"
#include "impctl/control/controller_io.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/method.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

/// Throws std::invalid_argument unless the controllers take the task (translation in 1 to 3
/// axes, or with all three rotational axes) and `parts` (the impedance's and the trajectory's
/// sizes) match it. Construction only.
inline void check_task_sizes(const TaskAxes& axes, std::initializer_list<std::pair<const char*, int>> parts) {
  if (const std::string why = axes.unsupported_reason(); !why.empty()) {
    throw std::invalid_argument("controller: task axes " + why);
  }
  for (const auto& [what, size] : parts) {
    if (size != axes.size()) {
      throw std::invalid_argument(std::string("controller: ") + what + " has " + std::to_string(size) +
                                  " coordinates; the task " + axes.to_string() + " has " + std::to_string(axes.size()));
    }
  }
}

/// Throws std::invalid_argument unless `impedance` has the task's geometry: made for `axes`
/// where the task has orientation (its errors then on SO(3)). Construction only.
inline void check_impedance_geometry(const TaskAxes& axes, const ImpedanceModel& impedance) {
  if (axes.has_orientation() && !(impedance.axes() && *impedance.axes() == axes)) {
    throw std::invalid_argument("controller: the task " + axes.to_string() +
                                " has orientation; its ImpedanceModel must be made for these axes "
                                "(ImpedanceModel(params, step, scheme, axes)), not for Euclidean coordinates");
  }
}

class ImpedanceController {
 public:
  virtual ~ImpedanceController() = default;
  virtual Method method() const noexcept = 0;
  /// the controller's belief about the robot
  virtual const RobotModel& model() const noexcept = 0;
  /// the end effector's coordinates the impedance acts on
  virtual const TaskAxes& task_axes() const noexcept = 0;

  int joint_count() const noexcept { return model().joint_count(); }
  int task_size() const noexcept { return task_axes().size(); }
  /// Sized for this controller. Not real-time: once per run.
  ControllerData make_data() const { return ControllerData(model(), task_size()); }
  ControllerInput make_input() const { return ControllerInput(joint_count(), task_size()); }
  ControllerOutput make_output() const { return ControllerOutput(joint_count(), task_size()); }

  /// Activation at the measured state: internal models start where the robot is, so that
  /// nothing jumps. Preconditions: `data` from make_data(), `in` sized as make_input().
  void reset(const ControllerInput& in, ControllerData& data) const noexcept {
    do_reset(in, data);
    data.reset_done = true;
  }
  /// One control cycle; `out` sized as make_output(). Preconditions as reset(), and reset()
  /// on this `data` first: a cycle on data never reset (PB-IC's model state would be
  /// make_data()'s zeros, kilonewtons of command on a real arm) commands tau = 0, computes
  /// nothing else and says so in out.not_reset, for every method and wrapper alike.
  void update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept {
    out.not_reset = !data.reset_done;
    if (out.not_reset) {
      out.tau.setZero();
      out.has_reference = false;
      return;
    }
    do_update(in, data, out);
  }

 private:
  /// what reset() and update() do for each method (data reset, for do_update)
  virtual void do_reset(const ControllerInput& in, ControllerData& data) const noexcept = 0;
  virtual void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept = 0;
};

}  // namespace impctl
