#pragma once
// A closed-loop contact simulation: the true robot integrated with a fixed RK4 step finer than
// the control period, the controller sampled at its period with zero-order hold (and an optional
// computation delay of whole samples), a wall, and a force sensor. Beside it runs the ideal
// reference: the desired impedance itself in contact with the same wall, driven by the same
// x_0(t) (the "model trajectory" of Fig. 5). The impedance error of a run is the robot's
// end-effector trajectory minus the reference's. An optional state-independent force F_int(t)
// (force_profile.hpp) acts on both, beside the wall's.
//
// Any RobotModel is the plant: H qddot + h = tau - J_WE^T F_int_W (Eq. 1), integrated by RK4,
// with F_int_W the wall's force at the end effector (a plane in W, wall.hpp) plus the profile's.
// The controller, the reference and the metrics see the task's coordinates (task_axes.hpp, x and
// y for the planar task). The ideal impedance moves in the task's coordinates; its position in W,
// where the wall acts on it, is the end effector's start position with the task coordinates
// replaced by the reference's (the other coordinates held).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "impctl/control/controller.hpp"
#include "impctl/control/force_torque_sensor.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_axes.hpp"
#include "impctl/sim/force_profile.hpp"
#include "impctl/sim/builtin_plant.hpp"
#include "impctl/sim/force_sensor.hpp"
#include "impctl/sim/ideal_impedance.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/run_metrics.hpp"
#include "impctl/sim/sample_observer.hpp"
#include "impctl/sim/sensor_fault.hpp"
#include "impctl/sim/simulation_sample.hpp"
#include "impctl/sim/wall.hpp"

namespace impctl {

struct SimulationSettings {
  double duration = 4.0;         ///< [s]
  double plant_step = 1e-4;      ///< RK4 step of the true robot and of the reference [s]
  double control_period = 1e-3;  ///< [s], a whole multiple of plant_step
  int computation_delay = 0;     ///< the torque computed at sample k is applied from sample k + delay
  double divergence_speed = 100.0;  ///< |xdot| [m/s] beyond which a run counts as diverged
  /// A run whose end effector was farther than these from the ideal impedance (its peak
  /// impedance error) has not realised the impedance: its status says "far from the model", not
  /// "ok" (run_metrics.hpp, settle_status). 5 cm and 0.5 rad: the paper's cases peak at 32 mm
  /// (PB-IC, doubled stiffness with the servo), the Panda's at millimetres and milliradians.
  double max_model_error = 0.05;              ///< [m]
  double max_model_orientation_error = 0.5;   ///< [rad], a task with orientation
  /// Bounds on one run, checked before it starts (validate(), and Simulation::run): the plant
  /// steps it will take (duration / plant_step) and, for a run that keeps its samples
  /// (validate_memory()), the memory they hold ((duration / control_period + 1) samples).
  double max_plant_steps = 1e8;   ///< the paper's 4 s at 1e-4 s is 4e4
  double max_memory_mb = 2048.0;  ///< [MB] of samples kept

  /// the bounds' estimates (a sample's vectors are inline: sizeof is all its memory)
  double plant_steps() const noexcept { return duration / plant_step; }
  double sample_memory_mb() const noexcept {
    return (std::floor(duration / control_period) + 1.0) * static_cast<double>(sizeof(SimulationSample)) / 1e6;
  }

  ParamErrors validate(const std::string& prefix = "simulation.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.positive(prefix + "max_plant_steps", max_plant_steps, "");
    check.positive(prefix + "max_memory_mb", max_memory_mb, "MB");
    check.positive(prefix + "duration", duration, "s");
    const bool step_ok = check.positive(prefix + "plant_step", plant_step, "s");
    const bool period_ok = check.positive(prefix + "control_period", control_period, "s");
    if (step_ok && period_ok) {
      const double ratio = control_period / plant_step;
      if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1.0) {
        check.fail(prefix + "control_period", format_number(control_period),
                   "must be a whole multiple of simulation.plant_step = " + format_number(plant_step) + " s");
      }
    }
    if (computation_delay < 0 || computation_delay > 1000) {
      check.fail(prefix + "computation_delay", std::to_string(computation_delay), "must be an integer in [0, 1000]");
    }
    check.positive(prefix + "divergence_speed", divergence_speed, "m/s");
    check.positive(prefix + "max_model_error", max_model_error, "m");
    check.positive(prefix + "max_model_orientation_error", max_model_orientation_error, "rad");
    // the work, estimated before anything runs: the field named is the factor out of its usual
    // range (more than 1000 plant steps per control period: the step; otherwise the duration)
    if (errors.empty() && !(plant_steps() <= max_plant_steps)) {
      const bool step_named = control_period / plant_step > 1000.0;
      check.fail(prefix + (step_named ? "plant_step" : "duration"), format_number(step_named ? plant_step : duration),
                 "makes " + format_number(std::round(plant_steps())) + " plant steps (" + prefix + "duration = " +
                     format_number(duration) + " s at " + prefix + "plant_step = " + format_number(plant_step) +
                     " s), beyond " + prefix + "max_plant_steps = " + format_number(max_plant_steps) +
                     " (a shorter run, a longer step, or a raised bound)");
    }
    return errors;
  }

  /// A run that keeps its samples (RunOptions::keep_samples): their memory within max_memory_mb,
  /// or an error naming the duration. Precondition: validate() is empty.
  ParamErrors validate_memory(const std::string& prefix = "simulation.") const {
    ParamErrors errors;
    if (!(sample_memory_mb() <= max_memory_mb)) {
      ParamChecker(errors).fail(prefix + "duration", format_number(duration),
                                "keeps " + format_number(std::floor(duration / control_period) + 1.0) + " samples, " +
                                    format_number(std::ceil(sample_memory_mb())) + " MB, beyond " + prefix +
                                    "max_memory_mb = " + format_number(max_memory_mb) +
                                    " (a shorter run, a raised bound, or a run that streams its samples)");
    }
    return errors;
  }
};

struct SimulationResult {
  std::vector<SimulationSample> samples;  ///< empty unless RunOptions::keep_samples
  RunMetrics metrics;
  long sample_count = 0;  ///< the samples the run took (kept or not)
  /// x_0's inside phases and their holds over the planned samples, the metrics' (run_metrics.hpp)
  std::vector<InsidePhase> phases;
  bool stopped = false;   ///< RunOptions::stop ended the run early
};

class Simulation {
 public:
  /// `plant` is the true robot (a BuiltinPlant on it and `wall` is made here); the controller
  /// holds its own (estimated) model. `axes` is the task, of impedance's and trajectory's size.
  /// All references must outlive the simulation; one Simulation may run on many threads at once
  /// (run() is const and keeps its state local).
  Simulation(const RobotModel& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
             const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
             const SensorFaultParams& fault = {});
  /// Any plant (plant.hpp: built-in, MuJoCo) whose step is s.plant_step; `wall` is the plane the
  /// plant's surface is at rest, against which the ideal impedance runs and x_0's phases are told.
  Simulation(const Plant& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
             const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
             const SensorFaultParams& fault = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Adds a state-independent F_int(t) (task coordinates) to the wall's force, for the robot and
  /// the reference alike (held over each plant step). `profile` must outlive the simulation;
  /// nullptr: none.
  void set_force_profile(const ForceProfile* profile) noexcept { reference_.set_force_profile(profile); }

  /// A wrist force/torque sensor (force_torque_sensor.hpp) instead of a reading of the contact
  /// wrench itself: it reads the true tool's weight (mass `tool_mass` at `tool_com_S` in S) and
  /// the contact, plus `offset_S`; the controller's side, `belief` (the mount, the sign and the
  /// tool it believes in), tares it at the start, at rest and out of contact, and compensates the
  /// believed tool's weight. The tool's own acceleration is not in the reading (quasi-static).
  /// The force sensor's noise, filter and delay then act on the compensated wrench.
  struct WristSensor {
    ForceTorqueSensorParams belief;
    double tool_mass = 0.0;                                ///< the true tool [kg]
    Eigen::Vector3d tool_com_S = Eigen::Vector3d::Zero();  ///< [m]
    SpatialVector offset_S = SpatialVector::Zero();        ///< the reading's offset [N, N m]
    /// mounted at E (S = E) under `tool`, the controllers believing `believed_tool`
    static WristSensor at_E(const PayloadParams& tool, const PayloadParams& believed_tool, const SpatialVector& offset) {
      WristSensor w;
      w.belief.tool_mass = believed_tool.mass;
      w.belief.tool_com_S = believed_tool.com_E;
      w.tool_mass = tool.mass;
      w.tool_com_S = tool.com_E;
      w.offset_S = offset;
      return w;
    }
  };
  void set_wrist_sensor(const WristSensor& wrist) { wrist_ = wrist; }

  /// One closed-loop run from rest at q_start; the controller's data is made here. By default
  /// the samples are kept (within max_memory_mb); `options` may stream them instead.
  SimulationResult run(const ImpedanceController& controller, const JointVector& q_start,
                       const RunOptions& options = {}) const;

  const Plant& plant() const noexcept { return plant_; }

 private:
  struct Run;
  std::unique_ptr<BuiltinPlant> own_plant_;  // when made from a RobotModel
  const Plant& plant_;
  TaskAxes axes_;
  const VirtualTrajectory& trajectory_;
  IdealImpedance reference_;  // the ideal impedance (ideal_impedance.hpp)
  ForceSensorParams sensor_;
  SimulationSettings s_;
  SensorFaultParams fault_;
  std::optional<WristSensor> wrist_;
};

}  // namespace impctl
