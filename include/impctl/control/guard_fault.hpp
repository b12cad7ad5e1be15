#pragma once
// What the guard (guarded_controller.hpp) reports: the fault it latched and what its limits did
// in one cycle. Its own header, so that code that reads a controller's diagnostics (the run
// metrics, the command line) does not depend on the guard's implementation.

#include <cstdint>

namespace impctl {

/// Why a GuardedController holds the robot (guarded_controller.hpp).
enum class Fault : std::uint8_t {
  kNone = 0,
  kNonFiniteJointPosition,
  kNonFiniteJointVelocity,
  kNonFiniteForce,
  kForceOutOfRange,
  kNonFiniteTime,
  kTimeWentBackwards,
  kBadTimeStep,        ///< not a whole number of control periods (within the tolerance), or zero
  kMissedCycles,       ///< more whole periods skipped than allowed
  kStaleMeasurement,   ///< measurement_age above the limit
  kStuckForceSensor,   ///< the same non-zero force, bit for bit, for too many cycles
  kNonFiniteCommand,   ///< the wrapped controller produced a non-finite torque or reference
  kJointPositionOutOfRange,  ///< a measured q outside [joint_min, joint_max]: an implausible reading
  kMomentOutOfRange,   ///< |moment| of F_int (a task with orientation) above the sensor's range
};

constexpr const char* fault_name(Fault f) {
  switch (f) {
    case Fault::kNone: return "none";
    case Fault::kNonFiniteJointPosition: return "non_finite_joint_position";
    case Fault::kNonFiniteJointVelocity: return "non_finite_joint_velocity";
    case Fault::kNonFiniteForce: return "non_finite_force";
    case Fault::kForceOutOfRange: return "force_out_of_range";
    case Fault::kNonFiniteTime: return "non_finite_time";
    case Fault::kTimeWentBackwards: return "time_went_backwards";
    case Fault::kBadTimeStep: return "bad_time_step";
    case Fault::kMissedCycles: return "missed_cycles";
    case Fault::kStaleMeasurement: return "stale_measurement";
    case Fault::kStuckForceSensor: return "stuck_force_sensor";
    case Fault::kNonFiniteCommand: return "non_finite_command";
    case Fault::kJointPositionOutOfRange: return "joint_position_out_of_range";
    case Fault::kMomentOutOfRange: return "moment_out_of_range";
  }
  return "?";
}

/// What the guards did in one cycle; bit i of a mask is joint i.
struct GuardDiagnostics {
  Fault fault = Fault::kNone;        ///< latched until reset()
  bool holding = false;              ///< the output is the hold, not the controller's
  std::uint32_t torque_limited = 0;  ///< joints clamped to the torque limit
  std::uint32_t rate_limited = 0;    ///< joints clamped by the torque-rate limit
  std::uint32_t reference_limited = 0;  ///< joints whose q_d was rate-limited
  int missed_cycles = 0;             ///< whole periods skipped before this cycle
};

}  // namespace impctl
