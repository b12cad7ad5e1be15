#include "impctl/control/guarded_controller.hpp"

namespace impctl {

GuardParams GuardParams::for_model(const RobotModel& model) {
  GuardParams g(model.joint_count());
  for (int i = 0; i < model.joint_count(); ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    g.joint_min(i) = j.position_min;
    g.joint_max(i) = j.position_max;
    if (std::isfinite(j.effort_max) && j.effort_max > 0.0) g.max_torque(i) = j.effort_max;
  }
  return g;
}

ParamErrors GuardParams::validate(const std::string& prefix, int joints) const {
  ParamErrors errors;
  ParamChecker check(errors);
  bool sized = true;
  for (const auto& [name, v] : {std::pair<const char*, const JointVector*>{"max_torque", &max_torque},
                                {"max_torque_rate", &max_torque_rate},
                                {"max_reference_rate", &max_reference_rate},
                                {"hold_damping", &hold_damping},
                                {"hold_stiffness", &hold_stiffness},
                                {"joint_min", &joint_min},
                                {"joint_max", &joint_max}}) {
    if (v->size() != joints) {
      check.fail(prefix + name, std::to_string(v->size()) + " entries",
                 "must have " + std::to_string(joints) + " (one per joint)");
      sized = false;
    }
  }
  check.positive(prefix + "control_period", control_period, "s");
  if (!(std::isfinite(period_tolerance) && period_tolerance > 0.0 && period_tolerance < 0.5)) {
    check.fail(prefix + "period_tolerance", format_number(period_tolerance), "must be a number in (0, 0.5)");
  }
  if (max_missed_cycles < 0) check.fail(prefix + "max_missed_cycles", std::to_string(max_missed_cycles), "must be >= 0");
  check.positive(prefix + "max_measurement_age", max_measurement_age, "s");
  check.positive(prefix + "force_range", force_range, "N");
  check.positive(prefix + "moment_range", moment_range, "N m");
  if (stuck_force_samples < 0) {
    check.fail(prefix + "stuck_force_samples", std::to_string(stuck_force_samples), "must be >= 0 (0: off)");
  }
  const auto positive_vector = [&](const char* name, const JointVector& v, const char* unit) {
    for (int i = 0; i < v.size(); ++i) {
      if (!(std::isfinite(v(i)) && v(i) > 0.0)) {
        check.fail(joint_entry(prefix + name, i), format_number(v(i)),
                   std::string("must be a finite number > 0 [") + unit + "]");
      }
    }
  };
  positive_vector("max_torque", max_torque, "N m");
  positive_vector("max_torque_rate", max_torque_rate, "N m/s");
  positive_vector("max_reference_rate", max_reference_rate, "rad/s");
  for (int i = 0; sized && i < joints; ++i) {
    if (!(std::isfinite(hold_damping(i)) && hold_damping(i) >= 0.0)) {
      check.fail(joint_entry(prefix + "hold_damping", i), format_number(hold_damping(i)),
                 "must be a finite number >= 0 [N m s/rad]");
    }
    const std::string joint = joint_entry("", i);
    if (std::isnan(joint_max(i))) {
      check.fail(prefix + "joint_max" + joint, format_number(joint_max(i)), "must be a number [rad] (inf: no limit)");
    } else if (!(joint_min(i) < joint_max(i))) {
      // either may be the one that is wrong: both are named
      check.fail(prefix + "joint_min" + joint, format_number(joint_min(i)),
                 "must be < guard.joint_max" + joint + " = " + format_number(joint_max(i)) + " [rad]");
      check.fail(prefix + "joint_max" + joint, format_number(joint_max(i)),
                 "must be > guard.joint_min" + joint + " = " + format_number(joint_min(i)) + " [rad]");
    }
    if (!(std::isfinite(hold_stiffness(i)) && hold_stiffness(i) >= 0.0)) {
      check.fail(joint_entry(prefix + "hold_stiffness", i), format_number(hold_stiffness(i)),
                 "must be a finite number >= 0 [N m/rad]");
    }
  }
  return errors;
}

GuardedController::GuardedController(const ImpedanceController& inner, const GuardParams& params)
    : ControllerWrapper(inner), p_(params) {
  if (params.max_torque.size() != inner.joint_count()) {
    throw std::invalid_argument("GuardedController: limits for " + std::to_string(params.max_torque.size()) +
                                " joints around a controller of " + std::to_string(inner.joint_count()));
  }
}

void GuardedController::do_reset(const ControllerInput& in, ControllerData& data) const noexcept {
  GuardedState& own = data.own<GuardedState>();
  GuardState& g = own.guard;
  g.fault = Fault::kNone;
  g.last_t = GuardState::kNaN;
  // the rate limit starts from the torque the robot applies, when known; else from zero
  if (in.tau_measured.size() == g.last_tau.size() && in.tau_measured.allFinite()) {
    g.last_tau = in.tau_measured;
  } else {
    g.last_tau.setZero();
  }
  // the first reference after activation is rate-limited from where the robot is
  g.seeded = in.q.allFinite();
  if (g.seeded) g.last_q_d = in.q;
  g.reference_interface = false;
  g.stuck_count = 0;
  g.last_force.setConstant(GuardState::kNaN);
  g.have_valid_q = in.q.allFinite();
  if (g.have_valid_q) g.last_valid_q = in.q;
  if (in.q.allFinite() && in.qdot.allFinite() && in.F_int_W.allFinite()) inner_.reset(in, own.inner);
}

void GuardedController::do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept {
  GuardedState& own = data.own<GuardedState>();
  GuardState& g = own.guard;
  GuardDiagnostics d;
  Fault found = check_input(in, g, d);
  if (g.fault == Fault::kNone && found == Fault::kNone) {
    g.last_valid_q = in.q;
    g.have_valid_q = true;
    inner_.update(in, own.inner, out);
    const bool finite = out.tau.allFinite() && (!out.has_reference || (out.q_d.allFinite() && out.qdot_d.allFinite() &&
                                                                        out.qddot_d.allFinite()));
    if (!finite) found = Fault::kNonFiniteCommand;
  }
  if (g.fault == Fault::kNone && found != Fault::kNone) g.fault = found;  // latch in this cycle
  if (g.fault != Fault::kNone) hold(in, g, out);
  limit(g, out, d);
  d.fault = g.fault;
  d.holding = g.fault != Fault::kNone;
  out.guard = d;
}

Fault GuardedController::check_input(const ControllerInput& in, GuardState& g, GuardDiagnostics& d) const noexcept {
  if (!in.q.allFinite()) return Fault::kNonFiniteJointPosition;
  if ((in.q.array() < p_.joint_min.array()).any() || (in.q.array() > p_.joint_max.array()).any()) {
    return Fault::kJointPositionOutOfRange;
  }
  if (!in.qdot.allFinite()) return Fault::kNonFiniteJointVelocity;
  if (!in.F_int_W.allFinite()) return Fault::kNonFiniteForce;
  if (!std::isfinite(in.t) || !std::isfinite(in.measurement_age)) return Fault::kNonFiniteTime;
  // N and N m apart: |f| against the force range, |n| against the moment range
  const TaskAxes& axes = inner_.task_axes();
  double force2 = 0.0, moment2 = 0.0;
  for (int i = 0; i < axes.size(); ++i) (axes.row(i) < 3 ? force2 : moment2) += in.F_int_W(i) * in.F_int_W(i);
  if (std::sqrt(force2) > p_.force_range) return Fault::kForceOutOfRange;
  if (std::sqrt(moment2) > p_.moment_range) return Fault::kMomentOutOfRange;
  Fault f = Fault::kNone;
  if (std::isfinite(g.last_t)) {
    const double step = in.t - g.last_t;
    if (step < 0.0) {
      f = Fault::kTimeWentBackwards;
    } else {
      const double periods = std::round(step / p_.control_period);
      if (periods < 1.0 || std::abs(step - periods * p_.control_period) > p_.period_tolerance * p_.control_period) {
        f = Fault::kBadTimeStep;
      } else {
        // compared as doubles: a huge step must not overflow the int (undefined behaviour)
        const double missed = periods - 1.0;
        d.missed_cycles = missed < 1e6 ? static_cast<int>(missed) : 1000000;
        if (missed > static_cast<double>(p_.max_missed_cycles)) f = Fault::kMissedCycles;
      }
    }
  }
  if (f == Fault::kNone && !(in.measurement_age <= p_.max_measurement_age)) f = Fault::kStaleMeasurement;
  // a stuck sensor repeats a non-zero reading bit for bit
  const bool repeated = in.F_int_W == g.last_force && !in.F_int_W.isZero(0.0);
  g.stuck_count = repeated ? g.stuck_count + 1 : 0;
  g.last_force = in.F_int_W;
  if (f == Fault::kNone && p_.stuck_force_samples > 0 && g.stuck_count >= p_.stuck_force_samples) {
    f = Fault::kStuckForceSensor;
  }
  if (in.t >= g.last_t || !std::isfinite(g.last_t)) g.last_t = in.t;  // time never moves back
  return f;
}

void GuardedController::hold(const ControllerInput& in, const GuardState& g, ControllerOutput& out) const noexcept {
  // a velocity (or position) that is stale or not finite gets no torque: zero instead
  const bool fresh = in.measurement_age <= p_.max_measurement_age;  // false for NaN
  const bool to_reference = p_.hold_mode == HoldMode::kReference;
  const bool have_target = g.reference_interface ? g.seeded : g.have_valid_q;
  const JointVector& target = g.reference_interface ? g.last_q_d : g.last_valid_q;
  for (int i = 0; i < out.tau.size(); ++i) {
    const bool velocity_ok = fresh && std::isfinite(in.qdot(i));
    double tau = velocity_ok ? -p_.hold_damping(i) * in.qdot(i) : 0.0;
    if (to_reference) {
      const bool position_ok = velocity_ok && have_target && std::isfinite(in.q(i));
      tau = position_ok ? tau + p_.hold_stiffness(i) * (target(i) - in.q(i)) : 0.0;
    }
    out.tau(i) = tau;
  }
  if (g.reference_interface && g.seeded) {
    out.has_reference = true;
    out.q_d = g.last_q_d;
    out.qdot_d.setZero();
    out.qddot_d.setZero();
  } else {
    out.has_reference = false;
  }
}

void GuardedController::limit(GuardState& g, ControllerOutput& out, GuardDiagnostics& d) const noexcept {
  for (int i = 0; i < out.tau.size(); ++i) {
    const std::uint32_t bit = 1u << i;
    double tau = out.tau(i);
    if (!std::isfinite(tau)) tau = 0.0;  // never reached: hold() is finite; kept as a last line
    const double clamped = std::clamp(tau, -p_.max_torque(i), p_.max_torque(i));
    if (clamped != tau) d.torque_limited |= bit;
    const double step = p_.max_torque_rate(i) * p_.control_period;
    const double rated = clamp_to_step(clamped, g.last_tau(i), step);
    if (rated != clamped) d.rate_limited |= bit;
    out.tau(i) = rated;
    g.last_tau(i) = rated;
  }
  if (out.has_reference) {
    g.reference_interface = true;
    if (g.seeded) {
      for (int i = 0; i < out.q_d.size(); ++i) {
        const double step = p_.max_reference_rate(i) * p_.control_period;
        const double q = clamp_to_step(out.q_d(i), g.last_q_d(i), step);
        if (q != out.q_d(i)) d.reference_limited |= 1u << i;
        out.q_d(i) = q;
      }
    }
    g.last_q_d = out.q_d;
    g.seeded = true;
  }
}

}  // namespace impctl
