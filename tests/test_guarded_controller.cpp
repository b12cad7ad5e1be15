// The guard around the controllers: pass-through, every input fault, the limits, the watchdog,
// and a seeded property test of a million updates per method.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"
#include "controller_session.hpp"
#include "build_kind.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

using Vec2 = Eigen::Vector2d;
using In = test::PlanarInput;
using Out = test::PlanarOutput;
constexpr double kDt = 1e-3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the three controllers on the paper's arm, each built twice (bare and guarded)
struct Stack {
  RobotScenario s = RobotScenario::paper_nominal();
  PlanarTwoLinkModel arm{test::true_arm(s)};
  TaskAxes axes = TaskAxes::planar_xy();
  WallSlideTrajectory trajectory = scenario_trajectory(s);
  ImpedanceModel model{s.impedance, kDt, IntegrationScheme::kExact};
  PdInverseDynamicsLoop pb_loop{s.pb_loop}, im_loop{s.im_loop};
  std::unique_ptr<ImpedanceController> make(Method m) {
    switch (m) {
      case Method::kDynamicsBased: return std::make_unique<DynamicsBasedController>(arm, axes, model, trajectory);
      case Method::kPositionBased: return std::make_unique<PositionBasedController>(arm, axes, model, trajectory, pb_loop);
      case Method::kInstantaneousModel:
        return std::make_unique<InstantaneousModelController>(arm, axes, model, trajectory, im_loop);
    }
    return nullptr;
  }
};

In valid_input(int k) {
  In in;
  in.q = Vec2(0.3 + 0.01 * std::sin(0.01 * k), 1.4);
  in.qdot = Vec2(0.1 * std::cos(0.01 * k), -0.05);
  in.F_int_W = Vec2(k % 300 < 150 ? 0.0 : 40.0 + k % 7, 0.0);
  in.t = kDt * k;
  return in;
}

GuardParams generous() {
  GuardParams g(2);
  g.max_torque.setConstant(1e9);
  g.max_torque_rate.setConstant(1e15);
  g.max_reference_rate.setConstant(1e9);
  return g;
}

TEST(Guard, ParamsValidate) {
  EXPECT_TRUE(GuardParams(2).validate("guard.", 2).empty());
  GuardParams g(2);
  g.control_period = 0;
  g.max_torque(1) = -1;
  g.hold_damping(0) = kNaN;
  g.period_tolerance = 0.7;
  const ParamErrors e = g.validate("guard.", 2);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].field, "guard.control_period");
  EXPECT_EQ(e[1].field, "guard.period_tolerance");
  EXPECT_EQ(e[2].field, "guard.max_torque[2]");
  EXPECT_EQ(e[3].field, "guard.hold_damping[1]");
}

TEST(Guard, ValidInputWithinLimitsPassesThroughBitUnchanged) {
  Stack st;
  for (Method m : kAllMethods) {
    auto bare_controller = st.make(m);
    test::Session bare(*bare_controller);
    auto inner = st.make(m);
    const GuardedController guard_controller(*inner, generous());
    test::Session guard(guard_controller);
    bare.reset(valid_input(0));
    guard.reset(valid_input(0));
    for (int k = 0; k < 2000; ++k) {
      Out a, b;
      bare.update(valid_input(k), a);
      guard.update(valid_input(k), b);
      ASSERT_EQ(b.guard.fault, Fault::kNone) << method_name(m) << " " << k;
      ASSERT_EQ(a.tau, b.tau) << method_name(m) << " " << k;  // bit for bit
      if (a.has_reference) {
        ASSERT_EQ(a.q_d, b.q_d);
      }
      ASSERT_EQ(b.guard.torque_limited | b.guard.rate_limited | b.guard.reference_limited, 0u);
    }
  }
}

struct BadInput {
  const char* name;
  std::function<void(In&)> spoil;
  Fault expected;
};

TEST(Guard, EveryInputFaultLatchesInItsCycleAndHolds) {
  const BadInput cases[] = {
      {"NaN q", [](In& in) { in.q(1) = kNaN; }, Fault::kNonFiniteJointPosition},
      {"inf qdot", [](In& in) { in.qdot(0) = std::numeric_limits<double>::infinity(); }, Fault::kNonFiniteJointVelocity},
      {"signalling NaN force", [](In& in) { in.F_int_W(0) = std::numeric_limits<double>::signaling_NaN(); },
       Fault::kNonFiniteForce},
      {"force beyond the sensor range", [](In& in) { in.F_int_W(0) = 2e4; }, Fault::kForceOutOfRange},
      {"NaN time", [](In& in) { in.t = kNaN; }, Fault::kNonFiniteTime},
      {"time goes back", [](In& in) { in.t -= 2 * kDt; }, Fault::kTimeWentBackwards},
      {"zero time step", [](In& in) { in.t -= kDt; }, Fault::kBadTimeStep},
      {"half a period", [](In& in) { in.t -= 0.5 * kDt; }, Fault::kBadTimeStep},
      {"four periods: three missed", [](In& in) { in.t += 3 * kDt; }, Fault::kMissedCycles},
      {"stale measurement", [](In& in) { in.measurement_age = 0.05; }, Fault::kStaleMeasurement},
  };
  Stack st;
  for (Method m : kAllMethods) {
    for (const auto& c : cases) {
      auto inner = st.make(m);
      const GuardedController guard_controller(*inner, GuardParams(2));
      test::Session guard(guard_controller);
      guard.reset(valid_input(0));
      Out out;
      for (int k = 0; k < 20; ++k) guard.update(valid_input(k), out);
      ASSERT_EQ(out.guard.fault, Fault::kNone);
      In bad = valid_input(20);
      c.spoil(bad);
      guard.update(bad, out);
      const std::string what = std::string(method_name(m)) + ": " + c.name;
      EXPECT_EQ(out.guard.fault, c.expected) << what << " gave " << fault_name(out.guard.fault);
      EXPECT_TRUE(out.guard.holding) << what;
      EXPECT_TRUE(out.tau.allFinite()) << what;
      // latched: a good input does not leave the hold
      guard.update(valid_input(21), out);
      EXPECT_EQ(out.guard.fault, c.expected) << what;
      // the hold is damping only (rate-limited towards it from the last torque)
      for (int k = 22; k < 400; ++k) guard.update(valid_input(k), out);
      EXPECT_LT((out.tau + GuardParams(2).hold_damping.cwiseProduct(valid_input(399).qdot)).norm(), test::kRoundoffTol) << what;
      // only reset() leaves it
      guard.reset(valid_input(400));
      guard.update(valid_input(400), out);
      EXPECT_EQ(out.guard.fault, Fault::kNone) << what;
    }
  }
}

TEST(Guard, MissedCyclesWithinTheAllowanceAreAccepted) {
  Stack st;
  auto inner = st.make(Method::kDynamicsBased);
  const GuardedController guard_controller(*inner, GuardParams(2));
  test::Session guard(guard_controller);  // max_missed_cycles = 2
  guard.reset(valid_input(0));
  Out out;
  guard.update(valid_input(0), out);
  guard.update(valid_input(3), out);  // two missed
  EXPECT_EQ(out.guard.fault, Fault::kNone);
  EXPECT_EQ(out.guard.missed_cycles, 2);
}

TEST(Guard, StuckForceSensor) {
  Stack st;
  auto inner = st.make(Method::kDynamicsBased);
  GuardParams g(2);
  g.stuck_force_samples = 10;
  const GuardedController guard_controller(*inner, g);
  test::Session guard(guard_controller);
  guard.reset(valid_input(0));
  Out out;
  for (int k = 0; k < 50; ++k) {  // zero force repeated: free space, not a stuck sensor
    In in = valid_input(k);
    in.F_int_W.setZero();
    guard.update(in, out);
  }
  EXPECT_EQ(out.guard.fault, Fault::kNone);
  for (int k = 50; k < 70; ++k) {
    In in = valid_input(k);
    in.F_int_W = Vec2(33.25, 0.0);  // the same non-zero reading every cycle
    guard.update(in, out);
    EXPECT_EQ(out.guard.fault == Fault::kStuckForceSensor, k >= 60) << k;
  }
}

// a controller that outputs what the test scripts
class Scripted final : public ImpedanceController {
 public:
  Vec2 tau = Vec2::Zero();
  Vec2 q_d = Vec2::Zero();
  bool reference = false;
  PlanarTwoLinkModel arm{PlanarTwoLinkParams{}};
  TaskAxes axes = TaskAxes::planar_xy();
  Method method() const noexcept override { return Method::kPositionBased; }
  const RobotModel& model() const noexcept override { return arm; }
  const TaskAxes& task_axes() const noexcept override { return axes; }
  void do_reset(const ControllerInput&, ControllerData&) const noexcept override {}
  void do_update(const ControllerInput&, ControllerData&, ControllerOutput& out) const noexcept override {
    out.tau = tau;
    out.has_reference = reference;
    out.q_d = q_d;
    out.qdot_d.setZero();
    out.qddot_d.setZero();
  }
};

TEST(Guard, TorqueRateAndReferenceLimits) {
  Scripted inner;
  GuardParams g(2);  // 87 N m, 1000 N m/s -> 1 N m per 1 ms cycle, 2.5 rad/s -> 2.5 mrad per cycle
  const GuardedController guard_controller(inner, g);
  test::Session guard(guard_controller);
  In in = valid_input(0);
  guard.reset(in);
  Out out;
  inner.tau = Vec2(500.0, -0.5);
  guard.update(in, out);
  // first cycle from zero torque: the rate limit, joint 0 also beyond the torque limit
  EXPECT_DOUBLE_EQ(out.tau(0), 1.0);
  EXPECT_DOUBLE_EQ(out.tau(1), -0.5);
  EXPECT_EQ(out.guard.torque_limited, 1u);
  EXPECT_EQ(out.guard.rate_limited, 1u);
  for (int k = 1; k < 200; ++k) guard.update(valid_input(k), out);
  EXPECT_DOUBLE_EQ(out.tau(0), 87.0);  // ramped to the torque limit, no further
  EXPECT_EQ(out.guard.fault, Fault::kNone);
  // activated where the robot applies 40 N m (tau_measured): the ramp starts there, bumpless
  In held = valid_input(0);
  held.tau_measured = Vec2(40.0, -0.5);
  guard.reset(held);
  inner.tau = Vec2(40.5, -0.5);
  guard.update(held, out);
  EXPECT_DOUBLE_EQ(out.tau(0), 40.5);  // within 1 N m of 40: untouched
  EXPECT_EQ(out.guard.rate_limited, 0u);
  inner.tau = Vec2(500.0, -0.5);
  guard.reset(held);
  guard.update(held, out);
  EXPECT_DOUBLE_EQ(out.tau(0), 41.0);  // from 40, one cycle's 1 N m
  // a reference jump is rate-limited from the configuration at reset
  Scripted ref;
  ref.reference = true;
  const GuardedController position_controller(ref, g);
  test::Session position(position_controller);
  position.reset(valid_input(0));
  ref.q_d = valid_input(0).q + Vec2(1.0, -1.0);
  position.update(valid_input(0), out);
  EXPECT_NEAR(out.q_d(0), valid_input(0).q(0) + 2.5e-3, test::kRoundoffTol);
  EXPECT_NEAR(out.q_d(1), valid_input(0).q(1) - 2.5e-3, test::kRoundoffTol);
  EXPECT_EQ(out.guard.reference_limited, 3u);
  // a non-finite command is a fault, and the hold keeps the last safe reference
  const Vec2 safe = out.q_d;
  ref.tau = Vec2(kNaN, 0.0);
  position.update(valid_input(1), out);
  EXPECT_EQ(out.guard.fault, Fault::kNonFiniteCommand);
  EXPECT_EQ(out.q_d, safe);
  EXPECT_TRUE(out.qdot_d.isZero());
  EXPECT_TRUE(out.tau.allFinite());
}

TEST(Guard, AMeasuredJointBeyondItsRangeIsAFault) {
  // fuzzing fed the controllers q = 1.5e5 rad, finite and absurd; a configured range rejects it
  GuardParams g(2);
  g.joint_min = Vec2(-3.0, -3.0);
  g.joint_max = Vec2(3.0, 3.0);
  ASSERT_TRUE(g.validate("guard.", 2).empty());
  Stack st;
  auto inner = st.make(Method::kPositionBased);
  const GuardedController guard_controller(*inner, g);
  test::Session guard(guard_controller);
  guard.reset(valid_input(0));
  Out out;
  In in = valid_input(1);
  in.t = kDt;
  guard.update(in, out);
  EXPECT_EQ(out.guard.fault, Fault::kNone);
  in = valid_input(2);
  in.t = 2 * kDt;
  in.q(1) = 3.5;
  guard.update(in, out);
  EXPECT_EQ(out.guard.fault, Fault::kJointPositionOutOfRange);
  EXPECT_TRUE(out.guard.holding);
  // the range is validated: min below max, max a number
  GuardParams bad(2);
  bad.joint_min(0) = 1.0;
  bad.joint_max(0) = 1.0;
  bad.joint_max(1) = kNaN;
  const ParamErrors e = bad.validate("guard.", 2);
  ASSERT_EQ(e.size(), 3u);  // min not below max names both
  EXPECT_EQ(e[0].field, "guard.joint_min[1]");
  EXPECT_EQ(e[1].field, "guard.joint_max[1]");
  EXPECT_EQ(e[2].field, "guard.joint_max[2]");
}

// Found by fuzzing: std::clamp(x, c - step, c + step) overshoots by an ulp of c when c is large,
// so a joint reference at 1.5e5 rad moved by step + 3e-11. The limit now holds as computed.
// any controller can be wrapped, a guard too: each keeps its own data. Two guards of the same
// limits (libfranka's rate, which acts here) give one's output bit for bit: the limits are
// idempotent; a fault latches in the outer, which holds
TEST(Guard, AGuardAroundAGuardIsOneGuard) {
  Stack st;
  GuardParams limits = generous();
  limits.max_torque_rate.setConstant(1000.0);
  for (Method m : kAllMethods) {
    auto method = st.make(m);
    const GuardedController once(*method, limits), inner(*method, limits), twice(inner, limits);
    test::Session a(once), b(twice);
    a.reset(valid_input(0));
    b.reset(valid_input(0));
    int rate_limited = 0;
    for (int k = 0; k < 400; ++k) {
      Out x, y;
      a.update(valid_input(k), x);
      b.update(valid_input(k), y);
      ASSERT_EQ(x.tau, y.tau) << method_name(m) << " " << k;
      rate_limited += x.guard.rate_limited != 0u;
    }
    EXPECT_GT(rate_limited, 0) << method_name(m);  // the limit acted: the test can see a second one
    In bad = valid_input(400);
    bad.F_int_W(0) = kNaN;
    Out y;
    b.update(bad, y);
    EXPECT_EQ(b.fault(), Fault::kNonFiniteForce) << method_name(m);
    EXPECT_TRUE(y.guard.holding);
  }
}

TEST(Guard, RateLimitsHoldExactlyInFloatingPoint) {
  const double c = 148704.36816797411, step = 2.5 * 1e-3;
  EXPECT_GT((c + step) - c, step);  // the naive bound overshoots
  const double r = clamp_to_step(c + 1.0, c, step);
  EXPECT_LE(r - c, step);
  EXPECT_GT(r - c, 0.99 * step);
  EXPECT_LE(c - clamp_to_step(c - 1.0, c, step), step);
  EXPECT_EQ(clamp_to_step(c + 1e-3, c, step), c + 1e-3);  // within the limit: unchanged
}

// A million updates per method, seeded: valid inputs mixed with every kind of bad one. Every
// output is finite and within the limits, faults are reported, and recovery needs reset().
TEST(Guard, PropertyAMillionUpdatesPerMethod) {
  Stack st;
  const GuardParams g(2);
  std::mt19937_64 rng(20031590685ULL);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double specials[] = {kNaN,
                             std::numeric_limits<double>::signaling_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             1e300,
                             -1e300,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max()};
  // a million in the release build, a tenth under the sanitizers (build_kind.hpp)
  constexpr long kUpdates = test::cases_for_this_build(1000000);
  // the fault a special value in one field must latch, where that is determined by the value
  // alone: kNone for a value that must pass, nullopt where it depends on the state (a huge but
  // finite q reaches the method, whose command may or may not be finite)
  struct Expected {
    bool known = true;  // false: the reason depends on the state, not on the value alone
    Fault fault = Fault::kNone;
  };
  const auto expected_fault = [](int field, double v) -> Expected {
    const bool finite = std::isfinite(v);
    if (!finite) {
      constexpr Fault by_field[] = {Fault::kNonFiniteJointPosition, Fault::kNonFiniteJointPosition,
                                    Fault::kNonFiniteJointVelocity, Fault::kNonFiniteJointVelocity,
                                    Fault::kNonFiniteForce,         Fault::kNonFiniteForce,
                                    Fault::kNonFiniteTime};
      return {true, by_field[field]};
    }
    if (std::abs(v) < 1.0) return {field != 6, Fault::kNone};  // subnormal
    if (field == 4 || field == 5) return {true, Fault::kForceOutOfRange};
    return {false, Fault::kNone};
  };
  for (Method m : kAllMethods) {
    auto inner = st.make(m);
    const GuardedController guard_controller(*inner, g);
    test::Session guard(guard_controller);
    guard.reset(valid_input(0));
    Vec2 last_tau = Vec2::Zero();
    Vec2 last_q_d = valid_input(0).q;
    double t = 0.0;
    long faults = 0, violations = 0, resets = 0;
    long unlatched = 0, wrong_reason = 0, spurious = 0, missed = 0, checked_reasons = 0, injected = 0;
    bool first_after_reset = true, time_off_grid = false;
    Out out;
    for (long k = 0; k < kUpdates; ++k) {
      t += kDt;
      In in = valid_input(static_cast<int>(k % 100000));
      in.t = t;
      Expected expected;
      const double r = u(rng);
      if (r < 0.01) {  // a special value somewhere
        double* fields[] = {&in.q(0), &in.q(1), &in.qdot(0), &in.qdot(1), &in.F_int_W(0), &in.F_int_W(1), &in.t};
        const int field = static_cast<int>(static_cast<std::size_t>(u(rng) * 7) % 7);
        const double value = specials[static_cast<std::size_t>(u(rng) * 8) % 8];
        *fields[field] = value;
        expected = expected_fault(field, value);
      } else if (r < 0.012) {
        in.q = Vec2(0.2, 0.0);  // stretched: J singular
      } else if (r < 0.014) {
        in.q = Vec2(0.1, 3.14159265358979);  // folded: J singular
      } else if (r < 0.016) {
        // a bad time step: off the period grid by 0.3 to 0.45 periods (the tolerance is 0.25);
        // the first cycle after a reset has no step to check
        in.t += kDt * (0.3 + 0.15 * u(rng)) * (u(rng) < 0.5 ? -1.0 : 1.0);
        expected = {true, first_after_reset ? Fault::kNone : Fault::kBadTimeStep};
      } else if (r < 0.017) {
        in.measurement_age = 1.0;
        expected = {true, Fault::kStaleMeasurement};
      }
      // a time off the grid that passed (the first after a reset is not checked) is the next
      // cycle's baseline: that cycle's step is then off too, or backwards
      if (time_off_grid) expected.known = false;
      const Fault before = guard.fault();
      guard.update(in, out);
      first_after_reset = false;
      time_off_grid = in.t != t && out.guard.fault == Fault::kNone;
      if (out.guard.fault != Fault::kNone) ++faults;
      if (before != Fault::kNone) {
        // latched: the same reason, and the hold, until reset()
        if (out.guard.fault != before || !out.guard.holding) ++unlatched;
      } else if (expected.known) {
        ++checked_reasons;
        const Fault e = expected.fault;
        injected += e != Fault::kNone ? 1 : 0;
        if (e == Fault::kNone && out.guard.fault != Fault::kNone) ++spurious;
        if (e != Fault::kNone && out.guard.fault == Fault::kNone) ++missed;
        if (e != Fault::kNone && out.guard.fault != Fault::kNone && out.guard.fault != e) ++wrong_reason;
      }
      const bool finite = out.tau.allFinite() && (!out.has_reference || out.q_d.allFinite());
      const bool in_limits = (out.tau.cwiseAbs().array() <= g.max_torque.array()).all() &&
                             ((out.tau - last_tau).cwiseAbs().array() <= g.max_torque_rate.array() * kDt).all();
      const bool ref_ok = !out.has_reference ||
                          ((out.q_d - last_q_d).cwiseAbs().array() <= g.max_reference_rate.array() * kDt).all();
      if (!finite || !in_limits || !ref_ok) ++violations;
      last_tau = out.tau;
      if (out.has_reference) last_q_d = out.q_d;
      if (out.guard.fault != Fault::kNone && u(rng) < 0.05) {  // recover now and then, at a valid state
        In good = valid_input(static_cast<int>(k % 100000));
        good.t = t;
        guard.reset(good);
        last_tau.setZero();
        last_q_d = good.q;
        first_after_reset = true;
        time_off_grid = false;
        ++resets;
      }
    }
    EXPECT_EQ(unlatched, 0) << method_name(m) << ": a latched fault changed or let go before reset()";
    EXPECT_EQ(wrong_reason, 0) << method_name(m) << ": a fault latched with another reason than the one injected";
    EXPECT_EQ(missed, 0) << method_name(m) << ": an injected fault did not latch in its cycle";
    EXPECT_EQ(spurious, 0) << method_name(m) << ": a fault latched on an input that must pass";
    EXPECT_GT(checked_reasons, kUpdates * 7 / 10) << method_name(m);
    EXPECT_GT(injected, kUpdates / 200) << method_name(m) << ": injections whose reason was checked";
    EXPECT_EQ(violations, 0) << method_name(m);
    EXPECT_GT(faults, kUpdates / 1000) << method_name(m);
    EXPECT_GT(resets, kUpdates / 10000) << method_name(m);
    RecordProperty(std::string(method_key(m)) + "_fault_cycles", std::to_string(faults));
  }
}

}  // namespace
}  // namespace impctl
