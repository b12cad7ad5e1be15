#pragma once
// A guard around any ImpedanceController: what reaches the robot is finite and within limits,
// whatever the measurement.
//
// Each cycle, in this order:
//   1. the input: q, qdot, F_int and t finite; q within [joint_min, joint_max] (a measurement
//      beyond the joint's travel is implausible); the force |f| [N] and, for a task with
//      orientation, the moment |n| [N m] of F_int = [f; n] within the sensor's ranges; t not going back;
//      the step since the last cycle a whole number n >= 1 of control periods (within
//      period_tolerance), with n - 1 <= max_missed_cycles; measurement_age <= max_measurement_age;
//      the same non-zero F_int, bit for bit, for no more than stuck_force_samples cycles.
//   2. if all passed and no fault is latched: the wrapped controller, whose torque and reference
//      must be finite.
//   3. a failed check latches a Fault (its reason) in the same cycle. While latched the output is
//      the hold, one of (hold_mode)
//        damping:   tau = -D_hold qdot
//        reference: tau = K_hold (q_hold - q) - D_hold qdot
//      where q_hold is the last safe joint reference (PB-IC, IM-IC), or the last valid measured
//      configuration (DB-IC, which has none); and, for the position interface, q_hold at rest.
//      The hold needs a measurement it can trust: where qdot (or, for the spring, q) is not
//      finite, or the measurement is older than max_measurement_age, that joint's hold torque is
//      zero (the robot's own brakes or safety layer take over). Only reset() leaves the hold.
//   4. always: |tau_i| <= max_torque_i; |tau_i - tau_i(previous)| <= max_torque_rate_i * period
//      (on the first cycle after reset(), from the input's tau_measured where it is finite, the
//      torque the robot applied at activation, else from zero); |q_d,i - q_d,i(previous)| <=
//      max_reference_rate_i * period (on the first cycle, from the configuration at reset()).
// A valid input whose command is within the limits passes through bit-unchanged. The
// diagnostics (which limit acted, why a fault) are in the output, never printed.
// Real-time safe: yes (no allocation, no exceptions, no I/O, no clock: the caller passes t).
//
// The guard's memory (the latched fault, the last torque and reference) is in the run's
// ControllerData (guard_state.hpp): a guard, like the method it wraps, is constant.
//
// impctl is a client-side library, not a safety-rated system: this is the behaviour of a good
// client driver, not a substitute for the robot's own safety layer.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "impctl/control/controller.hpp"
#include "impctl/control/guard_state.hpp"

namespace impctl {

/// What the guard outputs while a fault is latched (see above).
enum class HoldMode : std::uint8_t { kDamping, kReference };

struct GuardParams {
  /// The defaults below for n joints (the per-joint limits are sized n; default-constructed
  /// GuardParams have none, and validate() says so).
  explicit GuardParams(int joints = 0)
      : max_torque(JointVector::Constant(joints, 87.0)),
        max_torque_rate(JointVector::Constant(joints, 1000.0)),
        max_reference_rate(JointVector::Constant(joints, 2.5)),
        hold_damping(JointVector::Constant(joints, 10.0)),
        hold_stiffness(JointVector::Constant(joints, 100.0)),
        joint_min(JointVector::Constant(joints, -std::numeric_limits<double>::infinity())),
        joint_max(JointVector::Constant(joints, std::numeric_limits<double>::infinity())) {}
  double control_period = 1e-3;       ///< [s]
  double period_tolerance = 0.25;     ///< of a period, on each time step
  int max_missed_cycles = 2;          ///< whole periods that may be skipped between two cycles
  double max_measurement_age = 5e-3;  ///< [s]
  double force_range = 1e4;           ///< the sensor's range, on |f| of F_int = [f; n] [N]
  double moment_range = 1e3;          ///< on |n|, for a task with orientation [N m]
  int stuck_force_samples = 100;      ///< identical non-zero readings that mean a stuck sensor (0: off)
  /// The defaults for `model`'s joints, with its limits where the model gives them (a URDF's
  /// <limit>, an MJCF's range and actuator ctrlrange): joint_min and joint_max its position
  /// range, max_torque its effort. What the model leaves out keeps the default.
  static GuardParams for_model(const RobotModel& model);

  JointVector max_torque;          ///< [N m] (default 87: libfranka's large joints)
  JointVector max_torque_rate;     ///< [N m/s] (default 1000: libfranka)
  JointVector max_reference_rate;  ///< [rad/s], on q_d (default 2.5)
  JointVector hold_damping;        ///< D_hold [N m s/rad] (default 10)
  HoldMode hold_mode = HoldMode::kDamping;
  JointVector hold_stiffness;      ///< K_hold [N m/rad], hold_mode reference (default 100)
  /// the plausible range of a measured q [rad] (default: any finite value)
  JointVector joint_min;
  JointVector joint_max;

  /// Every problem, each naming prefix + field; every per-joint limit must have `joints` entries.
  ParamErrors validate(const std::string& prefix, int joints) const;
};

/// x limited to [center - step, center + step] such that |result - center| <= step holds as
/// computed in floating point: std::clamp against center + step alone can overshoot by an ulp
/// of center (a joint reference near 1e5 rad moves by step + 3e-11). Found by fuzzing.
inline double clamp_to_step(double x, double center, double step) noexcept {
  double r = std::clamp(x, center - step, center + step);
  while (r - center > step) r = std::nextafter(r, center);
  while (center - r > step) r = std::nextafter(r, center);
  return r;
}

class GuardedController final : public ControllerWrapper {
 public:
  /// Precondition: params.validate(prefix, inner.joint_count()) is empty. `inner` must outlive
  /// the guard; it may be any controller, a guard too (each has its own data).
  GuardedController(const ImpedanceController& inner, const GuardParams& params);

  Fault latched_fault(const ControllerData& data) const noexcept override {
    return data.made_by(this) ? data.own<GuardedState>().guard.fault : Fault::kNone;
  }
  const GuardParams& params() const noexcept { return p_; }

 private:
  /// a guard's own part of its data: its memory, beside the wrapped controller's data
  struct GuardedState final : WrapperState {
    GuardedState(int joints, int task_size, ControllerData inner) : WrapperState(std::move(inner)), guard(joints, task_size) {}
    GuardState guard;
  };
  std::unique_ptr<ControllerState> make_state() const override {
    return std::make_unique<GuardedState>(joint_count(), task_size(), inner_.make_data());
  }
  /// reset(): activation, or recovery from a fault: clears the fault; the torque-rate limit
  /// starts from zero torque. The wrapped controller is reset at the measured state when it is finite.
  void do_reset(const ControllerInput& in, ControllerData& data) const noexcept override;
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override;
  Fault check_input(const ControllerInput& in, GuardState& g, GuardDiagnostics& d) const noexcept;

  // the documented safe output: damping, or a spring to the last safe configuration
  void hold(const ControllerInput& in, const GuardState& g, ControllerOutput& out) const noexcept;

  void limit(GuardState& g, ControllerOutput& out, GuardDiagnostics& d) const noexcept;

  GuardParams p_;
};

}  // namespace impctl
