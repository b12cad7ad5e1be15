#pragma once
// Measurement faults injected into a simulation, between the sensors and the controller: what a
// real driver can hand a controller. Each starts at `time` and lasts `duration` (0: one control
// sample; for stuck_force, stale and time_jump it means "to the end of the run").
//
//   nan_force      F_int reads NaN in every axis
//   force_spike    F_int reads the true force plus `spike` [N]
//   stuck_force    F_int repeats the reading of the fault's first sample, bit for bit
//   stale          q, qdot and F_int repeat the fault's first sample; measurement_age = t - time
//   nan_velocity   qdot reads NaN
//   dropped_cycles the controller is not called (its last torque is applied again) for the duration
//   time_jump      the controller's clock reads t + `spike`(0) [s] from then on
//
// The true state and force are never touched: the samples keep both, so a test can tell what the
// controller saw from what happened.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

enum class SensorFaultKind { kNone, kNanForce, kForceSpike, kStuckForce, kStale, kNanVelocity, kDroppedCycles, kTimeJump };

constexpr std::string_view sensor_fault_key(SensorFaultKind k) {
  switch (k) {
    case SensorFaultKind::kNone: return "none";
    case SensorFaultKind::kNanForce: return "nan_force";
    case SensorFaultKind::kForceSpike: return "force_spike";
    case SensorFaultKind::kStuckForce: return "stuck_force";
    case SensorFaultKind::kStale: return "stale";
    case SensorFaultKind::kNanVelocity: return "nan_velocity";
    case SensorFaultKind::kDroppedCycles: return "dropped_cycles";
    case SensorFaultKind::kTimeJump: return "time_jump";
  }
  return "?";
}

inline constexpr SensorFaultKind kAllSensorFaults[] = {
    SensorFaultKind::kNone,  SensorFaultKind::kNanForce,    SensorFaultKind::kForceSpike,    SensorFaultKind::kStuckForce,
    SensorFaultKind::kStale, SensorFaultKind::kNanVelocity, SensorFaultKind::kDroppedCycles, SensorFaultKind::kTimeJump};

inline std::optional<SensorFaultKind> sensor_fault_from_key(std::string_view key) {
  for (SensorFaultKind k : kAllSensorFaults) {
    if (sensor_fault_key(k) == key) return k;
  }
  return std::nullopt;
}

/// "none, nan_force, ...": every key, for messages and docs
inline std::string sensor_fault_keys() {
  std::string text;
  for (SensorFaultKind k : kAllSensorFaults) text += (text.empty() ? "" : ", ") + std::string(sensor_fault_key(k));
  return text;
}

struct SensorFaultParams {
  SensorFaultKind kind = SensorFaultKind::kNone;
  double time = 1.0;      ///< onset [s]
  double duration = 0.0;  ///< [s]; 0: one sample, or to the end for stuck_force, stale, time_jump
  /// force_spike: added to F_int, one entry per task coordinate [N] (empty: 2e4 N along each);
  /// time_jump: entry 0 [s] (empty: 2e4 s)
  TaskVector spike;

  ParamErrors validate(const std::string& prefix, int task_size) const {
    ParamErrors errors;
    ParamChecker check(errors);
    if (spike.size() != 0 && spike.size() != task_size) {
      check.fail(prefix + "spike", std::to_string(spike.size()) + " entries",
                 "must have " + std::to_string(task_size) + " (one per task coordinate)");
    }
    check.nonnegative(prefix + "time", time, "s");
    check.nonnegative(prefix + "duration", duration, "s");
    if (!spike.allFinite()) check.fail(prefix + "spike", "(non-finite)", "must be finite");
    return errors;
  }

  /// the spike for a task of m coordinates
  TaskVector spike_for(int m) const { return spike.size() == 0 ? TaskVector(TaskVector::Constant(m, 2e4)) : spike; }
  /// Is the fault acting at sample time t (control period dt)?
  bool active(double t, double dt) const {
    if (kind == SensorFaultKind::kNone || t < time - 1e-9 * dt) return false;
    if (duration > 0.0) return t < time + duration - 1e-9 * dt;
    const bool persistent =
        kind == SensorFaultKind::kStuckForce || kind == SensorFaultKind::kStale || kind == SensorFaultKind::kTimeJump;
    return persistent || t < time + dt - 1e-9 * dt;
  }
};

}  // namespace impctl
