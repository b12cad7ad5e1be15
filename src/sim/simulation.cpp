#include "impctl/sim/simulation.hpp"

#include <Eigen/Cholesky>
#include <limits>
#include <stdexcept>

namespace impctl {

Simulation::Simulation(const RobotModel& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                       const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
                       const SensorFaultParams& fault)
    : own_plant_(std::make_unique<BuiltinPlant>(plant, wall.params(), s.plant_step)), plant_(*own_plant_), axes_(axes),
      wall_(wall), impedance_(impedance, s.plant_step, IntegrationScheme::kExact, axes), trajectory_(trajectory),
      sensor_(sensor), s_(s), fault_(fault) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
}

Simulation::Simulation(const Plant& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                       const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
                       const SensorFaultParams& fault)
    : plant_(plant), axes_(axes), wall_(wall), impedance_(impedance, s.plant_step, IntegrationScheme::kExact, axes),
      trajectory_(trajectory), sensor_(sensor), s_(s), fault_(fault) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
  if (std::abs(plant.step() - s.plant_step) > 1e-12 * s.plant_step) {
    throw std::invalid_argument("Simulation: the plant's step " + format_number(plant.step()) +
                                " s is not simulation.plant_step = " + format_number(s.plant_step) + " s");
  }
}

// One run's state and the physics that acts on it; everything a run changes is here, so that
// Simulation::run is const.
struct Simulation::Run {
  const Simulation& sim;
  Eigen::Vector3d p_rest_WE;  // the end effector's start position: the reference's other coordinates

  TaskVector external(double t) const {
    return sim.profile_ ? sim.profile_->at(t) : TaskVector(TaskVector::Zero(sim.axes_.size()));
  }
  // a task position in W: the rest position with the task's translational coordinates replaced
  Eigen::Vector3d in_world(const TaskVector& x, const Eigen::Vector3d& rest) const {
    return sim.axes_.position(x, rest);
  }
  // a task vector's translational part in W (zero elsewhere)
  Eigen::Vector3d along_axes(const TaskVector& f) const { return in_world(f, Eigen::Vector3d::Zero()); }
  // a task vector (a wrench along the task's axes) as a spatial vector of W (zero elsewhere)
  SpatialVector spatial(const TaskVector& f) const {
    SpatialVector w = SpatialVector::Zero();
    for (int i = 0; i < sim.axes_.size(); ++i) w(sim.axes_.row(i)) = f(i);
    return w;
  }

  // the wall's force on the reference, in task coordinates
  TaskVector wall_force(const TaskVector& x, const TaskVector& xdot) const {
    SpatialVector w = SpatialVector::Zero();
    w.head<3>() = sim.wall_.force(in_world(x, p_rest_WE), along_axes(xdot));
    return sim.axes_.select(w);
  }

  // the desired impedance against the wall: M xddot = K (x_0 (-) x) + B (xdot_0 - xdot) - F_wall(x, xdot),
  // by RK4 in the chart at x (x (+) z, z = 0 at the step's start; for a translational task x + z)
  void reference_step(TaskVector& x, TaskVector& xd, double t) const {
    const double h = sim.s_.plant_step;
    TaskVector x0, xd0;
    sim.trajectory_.sample(t, x0, xd0);  // x_0 held over the plant step
    const TaskVector f_ext = external(t);
    const TaskAxes& axes = sim.axes_;
    auto acc = [&](const TaskVector& z, const TaskVector& v) {
      const TaskVector p = axes.retract(x, z);
      return sim.impedance_.acceleration(p, v, x0, xd0, TaskVector(wall_force(p, v) + f_ext));
    };
    const TaskVector z1 = TaskVector::Zero(axes.size());
    const TaskVector a1 = acc(z1, xd);
    const TaskVector z2 = z1 + 0.5 * h * xd, v2 = xd + 0.5 * h * a1;
    const TaskVector a2 = acc(z2, v2);
    const TaskVector z3 = z1 + 0.5 * h * v2, v3 = xd + 0.5 * h * a2;
    const TaskVector a3 = acc(z3, v3);
    const TaskVector z4 = z1 + h * v3, v4 = xd + h * a3;
    const TaskVector a4 = acc(z4, v4);
    x = axes.retract(x, TaskVector(h / 6.0 * (xd + 2.0 * v2 + 2.0 * v3 + v4)));
    xd += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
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

  Run r{*this, Eigen::Vector3d::Zero()};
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
  r.p_rest_WE = state.X_WE.translation();
  TaskVector xm = axes_.coordinates(state.X_WE), xdm = TaskVector::Zero(axes_.size());  // the ideal reference
  std::vector<JointVector> pending(static_cast<std::size_t>(s_.computation_delay) + 1,
                                   state.bias);  // torque queue; starts holding gravity

  // x_0 depends on time alone: its inside phases are known before the run (the steady force's windows)
  std::vector<InsidePhase> phases;
  {
    TaskVector x0, xd0;
    bool inside_before = false;
    long begin = 0;
    for (int k = 0; k < samples; ++k) {
      trajectory_.sample(k * s_.control_period, x0, xd0);
      const bool inside = wall_.in_contact(r.in_world(x0, r.p_rest_WE));
      if (inside && !inside_before) begin = k;
      if (!inside && inside_before) phases.push_back({begin, k});
      inside_before = inside;
    }
  }
  RunMetricsAccumulator metrics(s_.control_period, &axes_, std::move(phases));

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
    sample.x_model = xm;
    sample.xdot_model = xdm;
    sample.force_model = r.wall_force(xm, xdm) + r.external(t);
    sample.in_contact = state.in_contact;
    sample.model_in_contact = wall_.in_contact(r.in_world(xm, r.p_rest_WE));
    sample.x0_inside = wall_.in_contact(r.in_world(x0, r.p_rest_WE));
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
      r.reference_step(xm, xdm, ti);
    }
    if (options.plant_steps_done != nullptr) options.plant_steps_done->fetch_add(substeps, std::memory_order_relaxed);
  }
  result.metrics = metrics.finish(known);
  result.sample_count = metrics.samples();
  return result;
}

}  // namespace impctl
