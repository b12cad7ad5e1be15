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
#include <memory>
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

  /// the fault a guard latched in this data, this controller's (Fault::kNone for a bare method,
  /// or for data another controller made)
  virtual Fault latched_fault(const ControllerData&) const noexcept { return Fault::kNone; }

  int joint_count() const noexcept { return model().joint_count(); }
  int task_size() const noexcept { return task_axes().size(); }
  /// Sized for this controller, with its own part (make_state). Not real-time: once per run.
  ControllerData make_data() const { return ControllerData(model(), make_state(), this); }
  ControllerInput make_input() const { return ControllerInput(joint_count(), task_size()); }
  ControllerOutput make_output() const { return ControllerOutput(joint_count(), task_size()); }

  /// Activation at the measured state: internal models start where the robot is, so that
  /// nothing jumps. Preconditions: `in` sized as make_input(); `data` from this controller's
  /// make_data() (another's is left as it was, not reset: update() then refuses it).
  void reset(const ControllerInput& in, ControllerData& data) const noexcept {
    if (!data.made_by(this)) return;
    do_reset(in, data);
    data.reset_done = true;
  }
  /// One control cycle; `out` sized as make_output(). Preconditions as reset(), and reset()
  /// on this `data` first: a cycle on data never reset (PB-IC's model state would be
  /// make_data()'s zeros, kilonewtons of command on a real arm), or on data another controller
  /// made, commands tau = 0, computes nothing else and says so in out.not_reset, for every
  /// method and wrapper alike.
  void update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept {
    out.not_reset = !data.reset_done || !data.made_by(this);
    if (out.not_reset) {
      out.tau.setZero();
      out.has_reference = false;
      return;
    }
    do_update(in, data, out);
  }

 private:
  /// the controller's own part of its data (nullptr: none, as DB-IC's). Not real-time.
  virtual std::unique_ptr<ControllerState> make_state() const { return nullptr; }
  /// what reset() and update() do for each method (data made by this controller, and reset for
  /// do_update)
  virtual void do_reset(const ControllerInput& in, ControllerData& data) const noexcept = 0;
  virtual void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept = 0;
};

/// A controller that wraps another (the guard, a user's probe or command source): the method,
/// the belief and the task are the wrapped one's, and the wrapped one's data lives in the
/// wrapper's own (WrapperState), so that either can be wrapped again. A derived wrapper that
/// keeps more makes a state derived from WrapperState.
class ControllerWrapper : public ImpedanceController {
 public:
  Method method() const noexcept override { return inner_.method(); }
  const RobotModel& model() const noexcept override { return inner_.model(); }
  const TaskAxes& task_axes() const noexcept override { return inner_.task_axes(); }
  const ImpedanceController& inner() const noexcept { return inner_; }

 protected:
  /// `inner` must outlive the wrapper.
  explicit ControllerWrapper(const ImpedanceController& inner) : inner_(inner) {}

  struct WrapperState : ControllerState {
    explicit WrapperState(ControllerData inner_data) : inner(std::move(inner_data)) {}
    ControllerData inner;  ///< the wrapped controller's, made by it
  };
  /// the wrapped controller's data inside this wrapper's
  static ControllerData& inner_data(ControllerData& data) noexcept { return data.own<WrapperState>().inner; }
  std::unique_ptr<ControllerState> make_state() const override {
    return std::make_unique<WrapperState>(inner_.make_data());
  }

  const ImpedanceController& inner_;
};

}  // namespace impctl
