#pragma once
// A controller and the data of one run, together: the stateful object a test drives cycle by
// cycle (reset, update, the guard's fault), as a robot's control loop holds them.
#include "impctl/control/controller.hpp"

namespace impctl::test {

class Session {
 public:
  explicit Session(const ImpedanceController& c) : c_(&c), data_(c.make_data()) {}
  void reset(const ControllerInput& in) noexcept { c_->reset(in, data_); }
  void update(const ControllerInput& in, ControllerOutput& out) noexcept { c_->update(in, data_, out); }
  /// the guard's latched fault (kNone for a bare method)
  Fault fault() const noexcept { return c_->latched_fault(data_); }
  ControllerData& data() noexcept { return data_; }
  const ImpedanceController& controller() const noexcept { return *c_; }

 private:
  const ImpedanceController* c_;
  ControllerData data_;
};

/// Inputs and outputs sized for the planar task (2 joints, x and y)
struct PlanarInput : ControllerInput {
  PlanarInput() : ControllerInput(2, 2) {}
};
struct PlanarOutput : ControllerOutput {
  PlanarOutput() : ControllerOutput(2, 2) {}
};

}  // namespace impctl::test
