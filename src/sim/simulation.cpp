#include "impctl/sim/simulation.hpp"

#include <Eigen/Cholesky>
#include <limits>
#include <stdexcept>

namespace impctl {

Simulation::Simulation(const RobotModel& plant, const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                       const VirtualTrajectory& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
                       const SensorFaultParams& fault)
    : plant_(plant), axes_(axes), wall_(wall), impedance_(impedance, s.plant_step, IntegrationScheme::kExact, axes),
      trajectory_(trajectory), sensor_(sensor), s_(s), fault_(fault) {
  check_task_sizes(axes_, {{"the impedance", impedance.size()}, {"the virtual trajectory", trajectory.size()}});
}

// One run's state and the physics that acts on it; everything a run changes is here, so that
// Simulation::run is const.
struct Simulation::Run {
  const Simulation& sim;
  RobotData plant;            // the plant's terms at the state last computed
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

  // F_int_W = [force; moment] at E, at the state in `plant` and time t [N, N m]: the wall's
  // (a force at E's origin: no moment there), plus the force profile's
  SpatialVector contact_wrench_W(double t) const {
    const Eigen::Vector3d v_WE = plant.V_WE.head<3>();
    SpatialVector w = spatial(external(t));
    w.head<3>() += sim.wall_.force(plant.X_WE.translation(), v_WE);
    return w;
  }

  // qddot = H^-1 [tau - h - J_WE^T F_int_W(p, v, t)]          (Eq. 1, F_int on the environment)
  JointVector forward_dynamics(const JointVector& q, const JointVector& qdot, const JointVector& tau, double t) {
    sim.plant_.compute(q, qdot, plant);
    const SpatialVector f = contact_wrench_W(t);
    return plant.H.ldlt().solve(tau - plant.h - plant.J_WE.transpose() * f);
  }

  // one RK4 step of the true robot, torque and external force held
  void rk4_plant(JointVector& q, JointVector& qdot, const JointVector& tau, double t) {
    const double h = sim.s_.plant_step;
    const JointVector a1 = forward_dynamics(q, qdot, tau, t);
    const JointVector q2 = q + 0.5 * h * qdot, v2 = qdot + 0.5 * h * a1;
    const JointVector a2 = forward_dynamics(q2, v2, tau, t);
    const JointVector q3 = q + 0.5 * h * v2, v3 = qdot + 0.5 * h * a2;
    const JointVector a3 = forward_dynamics(q3, v3, tau, t);
    const JointVector q4 = q + h * v3, v4 = qdot + h * a3;
    const JointVector a4 = forward_dynamics(q4, v4, tau, t);
    q += h / 6.0 * (qdot + 2.0 * v2 + 2.0 * v3 + v4);
    qdot += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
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

SimulationResult Simulation::run(const ImpedanceController& controller, const JointVector& q_start) const {
  if (controller.joint_count() != plant_.joint_count() || !(controller.task_axes() == axes_)) {
    throw std::invalid_argument("Simulation::run: a controller of " + std::to_string(controller.joint_count()) +
                                " joints on task " + controller.task_axes().to_string() + " for a plant of " +
                                std::to_string(plant_.joint_count()) + " joints on task " + axes_.to_string());
  }
  // the bounds of SimulationSettings, for a caller that did not validate
  if (const ParamErrors e = s_.validate(); !e.empty()) {
    throw std::invalid_argument("Simulation::run: " + e.front().message());
  }
  SimulationResult result;
  const int substeps = static_cast<int>(std::lround(s_.control_period / s_.plant_step));
  const int samples = static_cast<int>(std::floor(s_.duration / s_.control_period + 1e-9)) + 1;
  result.samples.reserve(static_cast<std::size_t>(samples));

  Run r{*this, plant_.make_data(), Eigen::Vector3d::Zero()};
  ControllerData data = controller.make_data();
  ForceSensor sensor(sensor_, s_.control_period);
  // the wrist sensor's reading of the true wrench and tool, and the controller's compensation
  std::optional<ForceTorqueSensor> wrist;
  const auto wrist_reading = [&](const SpatialVector& wrench_W) {
    return ForceTorqueSensor::reading_S(wrist_->belief, wrist_->tool_mass, wrist_->tool_com_S, wrench_W,
                                        r.plant.X_WE, plant_.gravity_W(), wrist_->offset_S);
  };
  const auto measured_wrench = [&](const SpatialVector& wrench_W) {
    return wrist ? TaskVector(axes_.select(wrist->contact_wrench_W(wrist_reading(wrench_W), r.plant.X_WE,
                                                                   plant_.gravity_W())))
                 : TaskVector(axes_.select(wrench_W));
  };
  const int n = plant_.joint_count();
  JointVector q = q_start, qdot = JointVector::Zero(n);
  plant_.compute(q, qdot, r.plant);
  r.p_rest_WE = r.plant.X_WE.translation();
  TaskVector xm = axes_.coordinates(r.plant.X_WE), xdm = TaskVector::Zero(axes_.size());  // the ideal reference
  std::vector<JointVector> pending(static_cast<std::size_t>(s_.computation_delay) + 1,
                                   r.plant.h);  // torque queue; starts holding gravity

  ControllerInput in = controller.make_input();
  ControllerOutput out = controller.make_output();
  ControllerInput frozen = in;  // the measurement at the fault's onset
  bool fault_started = false;
  in.q = q;
  in.qdot = qdot;
  if (wrist_) {  // tared at the start: at rest (and out of contact, or the contact is taken for offset)
    wrist.emplace(wrist_->belief);
    wrist->tare(wrist_reading(r.contact_wrench_W(0.0)), r.plant.X_WE, plant_.gravity_W());
  }
  in.F_int_W = sensor.measure(measured_wrench(r.contact_wrench_W(0.0)));
  in.tau_measured = pending.front();  // the plant holds its weight at the start: a bumpless activation
  controller.reset(in, data);

  for (int k = 0; k < samples; ++k) {
    const double t = k * s_.control_period;
    // sample: measure and compute
    plant_.compute(q, qdot, r.plant);
    SimulationSample sample;
    sample.t = t;
    sample.q = q;
    sample.qdot = qdot;
    sample.x = axes_.coordinates(r.plant.X_WE);
    sample.xdot = axes_.select(r.plant.V_WE);
    sample.force = axes_.select(r.contact_wrench_W(t));
    sample.force_measured = sensor.measure(measured_wrench(r.contact_wrench_W(t)));
    in.q = q;
    in.qdot = qdot;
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
    sample.q_d = out.has_reference ? out.q_d : JointVector(JointVector::Constant(n, ControllerOutput::kNaN));
    sample.x_model = xm;
    sample.xdot_model = xdm;
    sample.force_model = r.wall_force(xm, xdm) + r.external(t);
    sample.in_contact = wall_.in_contact(r.plant.X_WE.translation());
    sample.model_in_contact = wall_.in_contact(r.in_world(xm, r.p_rest_WE));
    sample.x0_inside = wall_.in_contact(r.in_world(x0, r.p_rest_WE));
    const bool finite = q.allFinite() && qdot.allFinite() && tau.allFinite();
    if (!finite || !(sample.xdot.norm() < s_.divergence_speed)) {
      result.metrics.diverged = true;
      result.metrics.diverged_at = t;
      result.metrics.status = finite ? "diverged: end-effector speed above simulation.divergence_speed"
                                     : "diverged: non-finite state or torque";
      if (finite) result.samples.push_back(sample);
      break;
    }
    result.samples.push_back(sample);
    // advance the plant and the reference to the next sample, torque held (zero-order hold)
    for (int i = 0; i < substeps; ++i) {
      const double ti = t + i * s_.plant_step;
      r.rk4_plant(q, qdot, tau, ti);
      r.reference_step(xm, xdm, ti);
    }
  }
  result.metrics = run_metrics(result.samples, s_.control_period, result.metrics, &axes_);
  return result;
}

}  // namespace impctl
