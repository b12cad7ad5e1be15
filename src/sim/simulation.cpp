#include "impctl/sim/simulation.hpp"

#include <Eigen/Cholesky>
#include <limits>
#include <stdexcept>

namespace impctl {

Simulation::Simulation(const RobotModel& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                       const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
                       const SensorFaultParams& fault)
    : own_plant_(std::make_unique<BuiltinPlant>(plant, wall.params(), s.plant_step)), plant_(*own_plant_), axes_(axes),
      trajectory_(trajectory), reference_(axes, wall, impedance, trajectory, s.plant_step), sensor_(sensor), s_(s),
      fault_(fault) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
}

Simulation::Simulation(const Plant& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                       const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
                       const SensorFaultParams& fault)
    : plant_(plant), axes_(axes), trajectory_(trajectory),
      reference_(axes, wall, impedance, trajectory, s.plant_step), sensor_(sensor), s_(s), fault_(fault) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
  if (std::abs(plant.step() - s.plant_step) > 1e-12 * s.plant_step) {
    throw std::invalid_argument("Simulation: the plant's step " + format_number(plant.step()) +
                                " s is not simulation.plant_step = " + format_number(s.plant_step) + " s");
  }
}

// One run's state and what acts on it; everything a run changes is here, so that Simulation::run
// is const.
struct Simulation::Run {
  const Simulation& sim;
  const IdealImpedance& reference;  // the desired impedance against the wall: the run's x_ideal

  TaskVector external(double t) const { return reference.external(t); }
  // a task vector (a wrench along the task's axes) as a spatial vector of W (zero elsewhere)
  SpatialVector spatial(const TaskVector& f) const {
    SpatialVector w = SpatialVector::Zero();
    for (int i = 0; i < sim.axes_.size(); ++i) w(sim.axes_.row(i)) = f(i);
    return w;
  }

  // what the driver hands the controller while the fault acts (the true state is untouched)
  void inject(ControllerInput& in, ControllerInput& frozen, bool& started) const {
    const SensorFaultParams& fault = sim.fault_;
    if (!started) {
      frozen = in;
      started = true;
    }
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    switch (fault.kind) {
      case SensorFaultKind::kNone: break;
      case SensorFaultKind::kNanForce: in.F_int_W.setConstant(kNaN); break;
      case SensorFaultKind::kForceSpike: in.F_int_W += fault.spike_for(sim.axes_.size()); break;
      case SensorFaultKind::kStuckForce: in.F_int_W = frozen.F_int_W; break;
      case SensorFaultKind::kStale:
        in.q = frozen.q;
        in.qdot = frozen.qdot;
        in.F_int_W = frozen.F_int_W;
        in.measurement_age = in.t - frozen.t;
        break;
      case SensorFaultKind::kNanVelocity: in.qdot.setConstant(kNaN); break;
      case SensorFaultKind::kDroppedCycles: break;
      case SensorFaultKind::kTimeJump: in.t += fault.spike_for(sim.axes_.size())(0); break;
    }
  }
};

SimulationResult Simulation::run(const ImpedanceController& controller, const JointVector& q_start,
                                 const RunOptions& options) const {
  if (controller.joint_count() != plant_.joint_count() || !(controller.task_axes() == axes_)) {
    throw std::invalid_argument("Simulation::run: a controller of " + std::to_string(controller.joint_count()) +
                                " joints on task " + controller.task_axes().to_string() + " for a plant of " +
                                std::to_string(plant_.joint_count()) + " joints on task " + axes_.to_string());
  }
  // the bounds of SimulationSettings, for a caller that did not validate
  ParamErrors bounds = s_.validate();
  if (bounds.empty() && options.keep_samples) bounds = s_.validate_memory();
  if (!bounds.empty()) throw std::invalid_argument("Simulation::run: " + bounds.front().message());
  SimulationResult result;
  RunMetrics known;  // what the run itself finds out (divergence, a stop)
  const int substeps = static_cast<int>(std::lround(s_.control_period / s_.plant_step));
  const int samples = static_cast<int>(std::floor(s_.duration / s_.control_period + 1e-9)) + 1;
  if (options.keep_samples) result.samples.reserve(static_cast<std::size_t>(samples));

  Run r{*this, reference_};
  const int n = plant_.joint_count();
  const std::unique_ptr<PlantData> plant_data = plant_.make_data();
  PlantState state(n);
  ControllerData data = controller.make_data();
  ForceSensor sensor(sensor_, s_.control_period);
  const Eigen::Vector3d g_W = plant_.gravity_W();
  // the wrist sensor's reading: the plant's own (MuJoCo's sensors: the tool's load on the flange,
  // whose opposite is what a massless tool would pass on), or the true tool's and the contact's
  // at rest; then the controller's compensation with the tool it believes in
  std::optional<ForceTorqueSensor> wrist;
  const auto wrist_reading = [&](const SpatialVector& wrench_W) {
    if (state.has_wrist_load) {
      return ForceTorqueSensor::reading_S(wrist_->belief, 0.0, Eigen::Vector3d::Zero(),
                                          SpatialVector(-state.wrist_load_W), state.X_WE, g_W, wrist_->offset_S);
    }
    return ForceTorqueSensor::reading_S(wrist_->belief, wrist_->tool_mass, wrist_->tool_com_S, wrench_W, state.X_WE,
                                        g_W, wrist_->offset_S);
  };
  const auto measured_wrench = [&](const SpatialVector& wrench_W) {
    return wrist ? TaskVector(axes_.select(wrist->contact_wrench_W(wrist_reading(wrench_W), state.X_WE, g_W)))
                 : TaskVector(axes_.select(wrench_W));
  };
  // F_int_W at time t: the plant's surfaces, plus the force profile's
  const auto contact_wrench_W = [&](double t) { return SpatialVector(r.spatial(r.external(t)) + state.contact_W); };
  plant_.reset(q_start, JointVector::Zero(n), *plant_data);
  plant_.sense(*plant_data, state);
  IdealImpedanceState model = reference_.start(state.X_WE);  // x_ideal, xdot_ideal
  std::vector<JointVector> pending(static_cast<std::size_t>(s_.computation_delay) + 1,
                                   state.bias);  // torque queue; starts holding gravity

  // x_0 depends on time alone: its inside phases and holds are known before the run (every count's)
  result.phases = reference_.inside_phases(model.p_rest_WE, s_.control_period, samples);
  RunMetricsAccumulator metrics(s_.control_period, &axes_, result.phases);

  ControllerInput in = controller.make_input();
  ControllerOutput out = controller.make_output();
  ControllerInput frozen = in;  // the measurement at the fault's onset
  bool fault_started = false;
  in.q = state.q;
  in.qdot = state.qdot;
  if (wrist_) {  // tared at the start: at rest (and out of contact, or the contact is taken for offset)
    wrist.emplace(wrist_->belief);
    wrist->tare(wrist_reading(contact_wrench_W(0.0)), state.X_WE, g_W);
  }
  in.F_int_W = sensor.measure(measured_wrench(contact_wrench_W(0.0)));
  in.tau_measured = pending.front();  // the plant holds its weight at the start: a bumpless activation
  controller.reset(in, data);

  SimulationSample sample;
  const auto keep = [&] {
    metrics.add(sample);
    if (options.observer != nullptr) options.observer->on_sample(sample);
    if (options.keep_samples) result.samples.push_back(sample);
  };
  for (int k = 0; k < samples; ++k) {
    const double t = k * s_.control_period;
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      result.stopped = true;
      known.status = "stopped at t = " + format_number(t) + " s";
      break;
    }
    // sample: measure (the first half of the plant's step) and compute
    if (k > 0) plant_.sense(*plant_data, state);
    sample.t = t;
    sample.q = state.q;
    sample.qdot = state.qdot;
    sample.x = axes_.coordinates(state.X_WE);
    sample.xdot = axes_.select(state.V_WE);
    const SpatialVector wrench_W = contact_wrench_W(t);
    sample.force = axes_.select(wrench_W);
    sample.force_measured = sensor.measure(measured_wrench(wrench_W));
    in.q = state.q;
    in.qdot = state.qdot;
    in.F_int_W = sample.force_measured;
    in.t = t;
    in.measurement_age = 0.0;
    in.tau_measured = pending.front();
    sample.fault_injected = fault_.active(t, s_.control_period);
    if (sample.fault_injected) r.inject(in, frozen, fault_started);
    sample.force_measured = in.F_int_W;
    sample.controller_called = !(sample.fault_injected && fault_.kind == SensorFaultKind::kDroppedCycles);
    if (sample.controller_called) controller.update(in, data, out);  // else out keeps the last command
    sample.guard = out.guard;
    sample.jacobian = out.jacobian;
    sample.ik_iterations = out.has_reference ? out.ik_iterations : 0;
    sample.ik_status = out.ik_status;
    // computation delay: the torque computed now is applied `delay` samples later
    for (std::size_t i = 0; i + 1 < pending.size(); ++i) pending[i] = pending[i + 1];
    pending.back() = out.tau;
    const JointVector tau = pending.front();
    TaskVector x0, xd0;
    trajectory_.sample(t, x0, xd0);
    sample.x0 = x0;
    sample.tau = tau;
    sample.reference = out.x_d;
    if (out.has_reference) {
      sample.q_d = out.q_d;
    } else {
      sample.q_d.setConstant(n, ControllerOutput::kNaN);
    }
    sample.x_ideal = model.x;
    sample.xdot_ideal = model.xdot;
    sample.force_ideal = reference_.force(model, t);
    sample.in_contact = state.in_contact;
    sample.ideal_in_contact = reference_.in_contact(model);
    sample.x0_depth = reference_.x0_depth(t, model.p_rest_WE);
    const bool finite = state.q.allFinite() && state.qdot.allFinite() && tau.allFinite();
    if (!finite || !(sample.xdot.norm() < s_.divergence_speed)) {
      known.diverged = true;
      known.diverged_at = t;
      known.status = finite ? "diverged: end-effector speed above simulation.divergence_speed"
                            : "diverged: non-finite state or torque";
      if (finite) keep();
      break;
    }
    keep();
    // advance the plant and the reference to the next sample, torque held (zero-order hold); the
    // force profile is held over each plant step
    for (int i = 0; i < substeps; ++i) {
      const double ti = t + i * s_.plant_step;
      plant_.advance(tau, r.spatial(r.external(ti)), *plant_data);
      reference_.step(model, ti);
    }
    if (options.plant_steps_done != nullptr) options.plant_steps_done->fetch_add(substeps, std::memory_order_relaxed);
  }
  result.metrics = metrics.finish(known);
  settle_status(result.metrics, s_.max_model_error, s_.max_model_orientation_error);
  result.sample_count = metrics.samples();
  return result;
}

}  // namespace impctl
