#pragma once
// A guard around any ImpedanceController: what reaches the robot is finite and within limits,
// whatever the measurement.
//
// Each cycle, in this order:
//   1. the input: q, qdot, F_int and t finite; q within [joint_min, joint_max] (a measurement
//      beyond the joint's travel is implausible); |F_int| within the sensor range; t not going back;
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
//      (from zero torque on the first cycle after reset()); |q_d,i - q_d,i(previous)| <=
//      max_reference_rate_i * period (on the first cycle, from the configuration at reset()).
// A valid input whose command is within the limits passes through bit-unchanged. The
// diagnostics (which limit acted, why a fault) are in the output, never printed.
// Real-time safe: yes (no allocation, no exceptions, no I/O, no clock: the caller passes t).
//
// impctl is a client-side library, not a safety-rated system: this is the behaviour of a good
// client driver, not a substitute for the robot's own safety layer.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "impctl/control/controller.hpp"

namespace impctl {

/// What the guard outputs while a fault is latched (see above).
enum class HoldMode : std::uint8_t { kDamping, kReference };

template <int Nq>
struct GuardParams {
  using JointVector = Eigen::Matrix<double, Nq, 1>;
  double control_period = 1e-3;       ///< [s]
  double period_tolerance = 0.25;     ///< of a period, on each time step
  int max_missed_cycles = 2;          ///< whole periods that may be skipped between two cycles
  double max_measurement_age = 5e-3;  ///< [s]
  double force_range = 1e4;           ///< the sensor's range, on |F_int| [N]
  int stuck_force_samples = 100;      ///< identical non-zero readings that mean a stuck sensor (0: off)
  JointVector max_torque = JointVector::Constant(87.0);         ///< [N m] (libfranka's large joints)
  JointVector max_torque_rate = JointVector::Constant(1000.0);  ///< [N m/s] (libfranka)
  JointVector max_reference_rate = JointVector::Constant(2.5);  ///< [rad/s], on q_d
  JointVector hold_damping = JointVector::Constant(10.0);       ///< D_hold [N m s/rad]
  HoldMode hold_mode = HoldMode::kDamping;
  JointVector hold_stiffness = JointVector::Constant(100.0);    ///< K_hold [N m/rad], hold_mode reference
  /// the plausible range of a measured q [rad] (default: any finite value)
  JointVector joint_min = JointVector::Constant(-std::numeric_limits<double>::infinity());
  JointVector joint_max = JointVector::Constant(std::numeric_limits<double>::infinity());

  ParamErrors validate(const std::string& prefix = "guard.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.positive(prefix + "control_period", control_period, "s");
    if (!(std::isfinite(period_tolerance) && period_tolerance > 0.0 && period_tolerance < 0.5)) {
      check.fail(prefix + "period_tolerance", format_number(period_tolerance), "must be a number in (0, 0.5)");
    }
    if (max_missed_cycles < 0) check.fail(prefix + "max_missed_cycles", std::to_string(max_missed_cycles), "must be >= 0");
    check.positive(prefix + "max_measurement_age", max_measurement_age, "s");
    check.positive(prefix + "force_range", force_range, "N");
    if (stuck_force_samples < 0) {
      check.fail(prefix + "stuck_force_samples", std::to_string(stuck_force_samples), "must be >= 0 (0: off)");
    }
    const auto positive_vector = [&](const char* name, const JointVector& v, const char* unit) {
      for (int i = 0; i < Nq; ++i) {
        if (!(std::isfinite(v(i)) && v(i) > 0.0)) {
          check.fail(prefix + name + "[" + std::to_string(i) + "]", format_number(v(i)),
                     std::string("must be a finite number > 0 [") + unit + "]");
        }
      }
    };
    positive_vector("max_torque", max_torque, "N m");
    positive_vector("max_torque_rate", max_torque_rate, "N m/s");
    positive_vector("max_reference_rate", max_reference_rate, "rad/s");
    for (int i = 0; i < Nq; ++i) {
      if (!(std::isfinite(hold_damping(i)) && hold_damping(i) >= 0.0)) {
        check.fail(prefix + "hold_damping[" + std::to_string(i) + "]", format_number(hold_damping(i)),
                   "must be a finite number >= 0 [N m s/rad]");
      }
      const std::string joint = "[" + std::to_string(i) + "]";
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
        check.fail(prefix + "hold_stiffness[" + std::to_string(i) + "]", format_number(hold_stiffness(i)),
                   "must be a finite number >= 0 [N m/rad]");
      }
    }
    return errors;
  }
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

template <int Nq, int Nx>
class GuardedController final : public ImpedanceController<Nq, Nx> {
 public:
  using Input = ControllerInput<Nq, Nx>;
  using Output = ControllerOutput<Nq, Nx>;
  using JointVector = Eigen::Matrix<double, Nq, 1>;

  /// Precondition: params.validate() is empty. `inner` must outlive the guard.
  GuardedController(ImpedanceController<Nq, Nx>& inner, const GuardParams<Nq>& params) : inner_(inner), p_(params) {}

  Method method() const noexcept override { return inner_.method(); }
  Fault fault() const noexcept { return fault_; }

  /// Activation, or recovery from a fault: clears the fault; the torque-rate limit starts from
  /// zero torque. The wrapped controller is reset at the measured state when it is finite.
  void reset(const Input& in) noexcept override {
    fault_ = Fault::kNone;
    last_t_ = std::numeric_limits<double>::quiet_NaN();
    last_tau_.setZero();
    // the first reference after activation is rate-limited from where the robot is
    seeded_ = in.q.allFinite();
    if (seeded_) last_q_d_ = in.q;
    reference_interface_ = false;
    stuck_count_ = 0;
    last_force_.setConstant(std::numeric_limits<double>::quiet_NaN());
    have_valid_q_ = in.q.allFinite();
    if (have_valid_q_) last_valid_q_ = in.q;
    if (in.q.allFinite() && in.qdot.allFinite() && in.f_int.allFinite()) inner_.reset(in);
  }

  void update(const Input& in, Output& out) noexcept override {
    GuardDiagnostics d;
    Fault found = check_input(in, d);
    if (fault_ == Fault::kNone && found == Fault::kNone) {
      last_valid_q_ = in.q;
      have_valid_q_ = true;
      inner_.update(in, out);
      const bool finite = out.tau.allFinite() && (!out.has_reference || (out.q_d.allFinite() && out.qdot_d.allFinite() &&
                                                                          out.qddot_d.allFinite()));
      if (!finite) found = Fault::kNonFiniteCommand;
    }
    if (fault_ == Fault::kNone && found != Fault::kNone) fault_ = found;  // latch in this cycle
    if (fault_ != Fault::kNone) hold(in, out);
    limit(out, d);
    d.fault = fault_;
    d.holding = fault_ != Fault::kNone;
    out.guard = d;
  }

 private:
  Fault check_input(const Input& in, GuardDiagnostics& d) noexcept {
    if (!in.q.allFinite()) return Fault::kNonFiniteJointPosition;
    if ((in.q.array() < p_.joint_min.array()).any() || (in.q.array() > p_.joint_max.array()).any()) {
      return Fault::kJointPositionOutOfRange;
    }
    if (!in.qdot.allFinite()) return Fault::kNonFiniteJointVelocity;
    if (!in.f_int.allFinite()) return Fault::kNonFiniteForce;
    if (!std::isfinite(in.t) || !std::isfinite(in.measurement_age)) return Fault::kNonFiniteTime;
    if (in.f_int.norm() > p_.force_range) return Fault::kForceOutOfRange;
    Fault f = Fault::kNone;
    if (std::isfinite(last_t_)) {
      const double step = in.t - last_t_;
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
    const bool repeated = in.f_int == last_force_ && !in.f_int.isZero(0.0);
    stuck_count_ = repeated ? stuck_count_ + 1 : 0;
    last_force_ = in.f_int;
    if (f == Fault::kNone && p_.stuck_force_samples > 0 && stuck_count_ >= p_.stuck_force_samples) {
      f = Fault::kStuckForceSensor;
    }
    if (in.t >= last_t_ || !std::isfinite(last_t_)) last_t_ = in.t;  // time never moves back
    return f;
  }

  // the documented safe output: damping, or a spring to the last safe configuration
  void hold(const Input& in, Output& out) const noexcept {
    // a velocity (or position) that is stale or not finite gets no torque: zero instead
    const bool fresh = in.measurement_age <= p_.max_measurement_age;  // false for NaN
    const bool to_reference = p_.hold_mode == HoldMode::kReference;
    const bool have_target = reference_interface_ ? seeded_ : have_valid_q_;
    const JointVector& target = reference_interface_ ? last_q_d_ : last_valid_q_;
    for (int i = 0; i < Nq; ++i) {
      const bool velocity_ok = fresh && std::isfinite(in.qdot(i));
      double tau = velocity_ok ? -p_.hold_damping(i) * in.qdot(i) : 0.0;
      if (to_reference) {
        const bool position_ok = velocity_ok && have_target && std::isfinite(in.q(i));
        tau = position_ok ? tau + p_.hold_stiffness(i) * (target(i) - in.q(i)) : 0.0;
      }
      out.tau(i) = tau;
    }
    if (reference_interface_ && seeded_) {
      out.has_reference = true;
      out.q_d = last_q_d_;
      out.qdot_d.setZero();
      out.qddot_d.setZero();
    } else {
      out.has_reference = false;
    }
  }

  void limit(Output& out, GuardDiagnostics& d) noexcept {
    for (int i = 0; i < Nq; ++i) {
      const std::uint32_t bit = 1u << i;
      double tau = out.tau(i);
      if (!std::isfinite(tau)) tau = 0.0;  // never reached: hold() is finite; kept as a last line
      const double clamped = std::clamp(tau, -p_.max_torque(i), p_.max_torque(i));
      if (clamped != tau) d.torque_limited |= bit;
      const double step = p_.max_torque_rate(i) * p_.control_period;
      const double rated = clamp_to_step(clamped, last_tau_(i), step);
      if (rated != clamped) d.rate_limited |= bit;
      out.tau(i) = rated;
      last_tau_(i) = rated;
    }
    if (out.has_reference) {
      reference_interface_ = true;
      if (seeded_) {
        for (int i = 0; i < Nq; ++i) {
          const double step = p_.max_reference_rate(i) * p_.control_period;
          const double q = clamp_to_step(out.q_d(i), last_q_d_(i), step);
          if (q != out.q_d(i)) d.reference_limited |= 1u << i;
          out.q_d(i) = q;
        }
      }
      last_q_d_ = out.q_d;
      seeded_ = true;
    }
  }

  ImpedanceController<Nq, Nx>& inner_;
  GuardParams<Nq> p_;
  Fault fault_ = Fault::kNone;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  JointVector last_tau_ = JointVector::Zero();
  JointVector last_q_d_ = JointVector::Zero();
  bool seeded_ = false;               // last_q_d_ holds a safe reference (or the configuration at reset)
  bool reference_interface_ = false;  // the wrapped controller gives a joint reference
  int stuck_count_ = 0;
  JointVector last_valid_q_ = JointVector::Zero();  // the last measured q that passed every check
  bool have_valid_q_ = false;
  Eigen::Matrix<double, Nx, 1> last_force_ = Eigen::Matrix<double, Nx, 1>::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace impctl
