#pragma once
// A closed-loop contact simulation: the true robot integrated with a fixed RK4 step finer than
// the control period, the controller sampled at its period with zero-order hold (and an optional
// computation delay of whole samples), a wall, and a force sensor. Beside it runs the ideal
// reference: the desired impedance itself in contact with the same wall, driven by the same
// x_0(t) (the "model trajectory" of Fig. 5). The impedance error of a run is the robot's
// end-effector trajectory minus the reference's. An optional state-independent force F_int(t)
// (force_profile.hpp) acts on both, beside the wall's.

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/fixed_robot_model.hpp"
#include "impctl/sim/force_profile.hpp"
#include "impctl/sim/force_sensor.hpp"
#include "impctl/sim/run_metrics.hpp"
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

  ParamErrors validate(const std::string& prefix = "simulation.") const {
    ParamErrors errors;
    ParamChecker check(errors);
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
    return errors;
  }
};

template <int Nq, int Nx>
struct SimulationResult {
  std::vector<SimulationSample<Nq, Nx>> samples;
  RunMetrics metrics;
};

template <int Nq, int Nx>
class Simulation {
 public:
  using JointVector = Eigen::Matrix<double, Nq, 1>;
  using TaskVector = Eigen::Matrix<double, Nx, 1>;

  /// `plant` is the true robot; the controller holds its own (estimated) model.
  Simulation(const FixedRobotModel<Nq, Nx>& plant, const Wall<Nx>& wall, const ImpedanceParams<Nx>& impedance,
             const VirtualTrajectory<Nx>& trajectory, const ForceSensorParams& sensor, const SimulationSettings& s,
             const SensorFaultParams<Nx>& fault = {})
      : plant_(plant), wall_(wall), impedance_(impedance, s.plant_step, IntegrationScheme::kExact),
        trajectory_(trajectory), sensor_(sensor), s_(s), fault_(fault) {}

  /// Adds a state-independent F_int(t) to the wall's force, for the robot and the reference
  /// alike (held over each plant step). `profile` must outlive the simulation; nullptr: none.
  void set_force_profile(const ForceProfile<Nx>* profile) noexcept { profile_ = profile; }

  SimulationResult<Nq, Nx> run(ImpedanceController<Nq, Nx>& controller, const JointVector& q_start) const {
    SimulationResult<Nq, Nx> result;
    const int substeps = static_cast<int>(std::lround(s_.control_period / s_.plant_step));
    const int samples = static_cast<int>(std::floor(s_.duration / s_.control_period + 1e-9)) + 1;
    result.samples.reserve(static_cast<std::size_t>(samples));

    ForceSensor<Nx> sensor(sensor_, s_.control_period);
    JointVector q = q_start, qdot = JointVector::Zero();
    TaskVector xm = plant_.forward_kinematics(q), xdm = TaskVector::Zero();  // the ideal reference
    std::vector<JointVector> pending(static_cast<std::size_t>(s_.computation_delay) + 1,
                                     plant_.bias(q, qdot));  // torque queue; starts holding gravity

    ControllerInput<Nq, Nx> in;
    ControllerOutput<Nq, Nx> out;
    ControllerInput<Nq, Nx> frozen;  // the measurement at the fault's onset
    bool fault_started = false;
    in.q = q;
    in.qdot = qdot;
    in.f_int = sensor.measure(contact_force(q, qdot, 0.0));
    controller.reset(in);

    for (int k = 0; k < samples; ++k) {
      const double t = k * s_.control_period;
      // sample: measure and compute
      SimulationSample<Nq, Nx> sample;
      sample.t = t;
      sample.q = q;
      sample.qdot = qdot;
      sample.x = plant_.forward_kinematics(q);
      sample.xdot = plant_.jacobian(q) * qdot;
      sample.force = contact_force(q, qdot, t);
      sample.force_measured = sensor.measure(sample.force);
      in.q = q;
      in.qdot = qdot;
      in.f_int = sample.force_measured;
      in.t = t;
      in.measurement_age = 0.0;
      sample.fault_injected = fault_.active(t, s_.control_period);
      if (sample.fault_injected) inject(in, frozen, fault_started);
      sample.force_measured = in.f_int;
      sample.controller_called = !(sample.fault_injected && fault_.kind == SensorFaultKind::kDroppedCycles);
      if (sample.controller_called) controller.update(in, out);  // else out keeps the last command
      sample.guard = out.guard;
      sample.jacobian = out.jacobian;
      // computation delay: the torque computed now is applied `delay` samples later
      for (std::size_t i = 0; i + 1 < pending.size(); ++i) pending[i] = pending[i + 1];
      pending.back() = out.tau;
      const JointVector tau = pending.front();
      TaskVector x0, xd0;
      trajectory_.sample(t, x0, xd0);
      sample.x0 = x0;
      sample.tau = tau;
      sample.reference = out.x_d;
      sample.q_d = out.has_reference ? out.q_d : Eigen::Matrix<double, Nq, 1>::Constant(ControllerOutput<Nq, Nx>::kNaN);
      sample.x_model = xm;
      sample.xdot_model = xdm;
      sample.force_model = wall_.force(xm, xdm) + external(t);
      sample.in_contact = wall_.in_contact(sample.x);
      sample.model_in_contact = wall_.in_contact(xm);
      sample.x0_inside = wall_.in_contact(x0);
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
        rk4_plant(q, qdot, tau, ti);
        reference_step(xm, xdm, ti);
      }
    }
    result.metrics = run_metrics(result.samples, s_.control_period, result.metrics);
    return result;
  }

  /// F_int at the robot's state and time t [N]: the wall's, plus the force profile's
  TaskVector contact_force(const JointVector& q, const JointVector& qdot, double t) const {
    return wall_.force(plant_.forward_kinematics(q), plant_.jacobian(q) * qdot) + external(t);
  }

 private:
  // what the driver hands the controller while the fault acts (the true state is untouched)
  void inject(ControllerInput<Nq, Nx>& in, ControllerInput<Nq, Nx>& frozen, bool& started) const {
    if (!started) {
      frozen = in;
      started = true;
    }
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    switch (fault_.kind) {
      case SensorFaultKind::kNone: break;
      case SensorFaultKind::kNanForce: in.f_int.setConstant(kNaN); break;
      case SensorFaultKind::kForceSpike: in.f_int += fault_.spike; break;
      case SensorFaultKind::kStuckForce: in.f_int = frozen.f_int; break;
      case SensorFaultKind::kStale:
        in.q = frozen.q;
        in.qdot = frozen.qdot;
        in.f_int = frozen.f_int;
        in.measurement_age = in.t - frozen.t;
        break;
      case SensorFaultKind::kNanVelocity: in.qdot.setConstant(kNaN); break;
      case SensorFaultKind::kDroppedCycles: break;
      case SensorFaultKind::kTimeJump: in.t += fault_.spike(0); break;
    }
  }

  TaskVector external(double t) const { return profile_ ? profile_->at(t) : TaskVector::Zero(); }

  // qddot = H^-1 [tau - h - J^T F_int(x, xdot, t)]          (Eq. 1, F_int on the environment)
  JointVector forward_dynamics(const JointVector& q, const JointVector& qdot, const JointVector& tau, double t) const {
    const TaskVector f = contact_force(q, qdot, t);
    return plant_.inertia(q).ldlt().solve(tau - plant_.bias(q, qdot) - plant_.jacobian(q).transpose() * f);
  }

  // one RK4 step of the true robot, torque and external force held
  void rk4_plant(JointVector& q, JointVector& qdot, const JointVector& tau, double t) const {
    const double h = s_.plant_step;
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

  // the desired impedance against the wall: M xddot = K (x_0 - x) + B (xdot_0 - xdot) - F_wall(x, xdot)
  void reference_step(TaskVector& x, TaskVector& xd, double t) const {
    const double h = s_.plant_step;
    TaskVector x0, xd0;
    trajectory_.sample(t, x0, xd0);  // x_0 held over the plant step
    const TaskVector f_ext = external(t);
    auto acc = [&](const TaskVector& p, const TaskVector& v) {
      return impedance_.acceleration(p, v, x0, xd0, wall_.force(p, v) + f_ext);
    };
    const TaskVector a1 = acc(x, xd);
    const TaskVector p2 = x + 0.5 * h * xd, v2 = xd + 0.5 * h * a1;
    const TaskVector a2 = acc(p2, v2);
    const TaskVector p3 = x + 0.5 * h * v2, v3 = xd + 0.5 * h * a2;
    const TaskVector a3 = acc(p3, v3);
    const TaskVector p4 = x + h * v3, v4 = xd + h * a3;
    const TaskVector a4 = acc(p4, v4);
    x += h / 6.0 * (xd + 2.0 * v2 + 2.0 * v3 + v4);
    xd += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }

  const FixedRobotModel<Nq, Nx>& plant_;
  const Wall<Nx>& wall_;
  ImpedanceModel<Nx> impedance_;
  const VirtualTrajectory<Nx>& trajectory_;
  ForceSensorParams sensor_;
  SimulationSettings s_;
  SensorFaultParams<Nx> fault_;
  const ForceProfile<Nx>* profile_ = nullptr;
};

}  // namespace impctl
