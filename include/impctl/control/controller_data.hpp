#pragma once
// Everything a controller changes while it runs (Model/Data, as RobotModel/RobotData): the
// terms of its robot model at the measured state, which every method computes, and the
// controller's own part, made by that controller: PB-IC's model state, the guard's memory and
// the data of the method it wraps, a user's own method's state. A controller object is constant;
// each run (each thread) owns one ControllerData, made once by the controller's make_data() and
// sized there, and usable with that controller only (ImpedanceController::update()).

#include <memory>

#include "impctl/robot/robot_model.hpp"

namespace impctl {

/// A controller's own part of its data: what only that method (or wrapper) reads and writes. A
/// controller makes it (ImpedanceController::make_state) and reads it back with
/// ControllerData::own<T>(), T the type it made.
struct ControllerState {
  virtual ~ControllerState() = default;
};

class ControllerData {
 public:
  /// Sized for `belief` (n joints), with `own` the part of the controller at `owner` (nullptr:
  /// none). Not real-time.
  ControllerData(const RobotModel& belief, std::unique_ptr<ControllerState> own, const void* owner)
      : robot(belief.make_data()), own_(std::move(own)), owner_(owner) {}

  RobotData robot;          ///< the belief at the measured (q, qdot): one compute() per cycle
  bool reset_done = false;  ///< set by ImpedanceController::reset(); update() needs it

  /// the own part, as the type the owner made (precondition: made_by(the caller))
  template <class State>
  State& own() noexcept {
    return static_cast<State&>(*own_);
  }
  template <class State>
  const State& own() const noexcept {
    return static_cast<const State&>(*own_);
  }
  /// whether the controller at `controller` made this data
  bool made_by(const void* controller) const noexcept { return owner_ == controller; }

 private:
  std::unique_ptr<ControllerState> own_;
  const void* owner_;
};

}  // namespace impctl
