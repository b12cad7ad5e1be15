// Every guard proven wired in: each measurement fault, injected into the closed-loop planar task
// (configs/guarded-nominal.yaml), latches its fault in the cycle the guard can see it, the robot
// gets the hold from then on, and the method behind the guard never sees the bad value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impctl/yaml/scenario_config.hpp"
#include "build_kind.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

constexpr double kLoopDt = 1e-3;

RobotScenario guarded(const std::vector<yaml::Override>& overrides = {}) {
  const auto r = yaml::ScenarioSource::from_file(std::string(IMPCTL_SOURCE_DIR) + "/configs/guarded-nominal.yaml")
                     .load(overrides);
  EXPECT_TRUE(r.ok()) << (r.errors.empty() ? "" : r.errors.front().message());
  return r.scenario;
}

// Sits between the guard and the method and records what the method was given (its record is
// mutable: a probe serves one run, not many).
class Probe final : public ControllerWrapper {
 public:
  Probe(const ImpedanceController& inner, const GuardParams& limits) : ControllerWrapper(inner), limits_(limits) {}
  void do_reset(const ControllerInput& in, ControllerData& data) const noexcept override {
    inner_.reset(in, inner_data(data));
  }
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override {
    ++calls;
    last_t = in.t;
    const bool good = in.q.allFinite() && in.qdot.allFinite() && in.F_int_W.allFinite() && std::isfinite(in.t) &&
                      in.F_int_W.norm() <= limits_.force_range && in.measurement_age <= limits_.max_measurement_age;
    if (!good) ++bad_inputs;
    inner_.update(in, inner_data(data), out);
  }
  mutable int calls = 0;
  mutable int bad_inputs = 0;
  mutable double last_t = -1.0;

 private:
  GuardParams limits_;
};

struct Case {
  const char* kind;
  std::vector<yaml::Override> extra;
  Fault expected;
  double latched_at;  // [s]
};

double first_sample_older_than(double onset, double age) {
  int k = 0;
  while (!(k * kLoopDt - onset > age)) ++k;
  return k * kLoopDt;
}

std::string yaml_text(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

std::string name_of(Method m, const Case& c) { return std::string(method_key(m)) + " " + c.kind; }

class GuardInTheLoop : public ::testing::TestWithParam<Method> {};

TEST_P(GuardInTheLoop, EveryInjectedFaultLatchesHoldsAndNeverReachesTheMethod) {
  const Method method = GetParam();
  const std::vector<Case> cases = {
      {"nan_force", {}, Fault::kNonFiniteForce, 1.0},
      {"force_spike", {}, Fault::kForceOutOfRange, 1.0},
      // the 100th identical non-zero reading after the first
      {"stuck_force", {}, Fault::kStuckForceSensor, 1.0 + 100 * kLoopDt},
      // the first sample whose age t - 1 s exceeds max_measurement_age (5 ms; at t = 1.005 the
      // age is 5 ms plus a rounding of t = 1005 * dt, so that sample, by a hair)
      {"stale", {}, Fault::kStaleMeasurement, first_sample_older_than(1.0, 5e-3)},
      {"nan_velocity", {}, Fault::kNonFiniteJointVelocity, 1.0},
      // 5 ms without the controller: the next cycle sees 5 missed periods (> 2)
      {"dropped_cycles", {{"fault.duration", "0.005"}}, Fault::kMissedCycles, 1.0 + 5 * kLoopDt},
      {"time_jump", {{"fault.spike", "[0.5, 0]"}}, Fault::kMissedCycles, 1.0},
  };
  // Three sets of limits: the task's own (guarded-nominal: 250 N m, 1e5 N m/s, which the task
  // never reaches), libfranka's (87 N m, 1000 N m/s: the rate limit acts hundreds of times), and
  // a tight one (20 N m, 1000 N m/s: the torque limit acts too).
  // Under the sanitizers (make test's second build) the tight set alone, where both limits act:
  // the same code, a third of the runs.
  std::vector<std::pair<const char*, std::vector<yaml::Override>>> limit_sets = {
      {"guarded-nominal", {}},
      {"libfranka", {{"guard.max_torque", "87"}, {"guard.max_torque_rate", "1000"}}},
      {"tight", {{"guard.max_torque", "20"}, {"guard.max_torque_rate", "1000"}}},
  };
  if (test::kSanitizedBuild) limit_sets.erase(limit_sets.begin(), limit_sets.begin() + 2);
  for (const auto& [limits_name, limit_overrides] : limit_sets) {
    // guarded with these limits and fault-free: what the cycles before the fault must be
    const auto reference = run_robot_scenario(guarded(limit_overrides), method);
    for (const Case& c : cases) {
      std::vector<yaml::Override> o = limit_overrides;
      o.push_back({"fault.kind", c.kind});
      o.push_back({"fault.time", "1"});
      o.insert(o.end(), c.extra.begin(), c.extra.end());
      RobotScenario s = guarded(o);
      const std::string what = name_of(method, c) + " under " + limits_name + " limits";
      const GuardParams limits = scenario_guard_params(s);
      s.guard_enabled = false;  // the method bare; the guard is built here around the probe
      RobotController bare(s, method);
      Probe probe(bare.method(), limits);
      const GuardedController guard(probe, limits);
      const auto run = run_robot_scenario(s, guard);

      ASSERT_FALSE(run.metrics.diverged) << what << ": " << run.metrics.status;
      EXPECT_EQ(run.metrics.fault, fault_name(c.expected)) << what;
      EXPECT_NEAR(run.metrics.fault_at, c.latched_at, test::kTimeTol) << what;
      EXPECT_EQ(probe.bad_inputs, 0) << what << ": the method saw a bad measurement";
      EXPECT_LT(probe.last_t, c.latched_at - 0.5 * kLoopDt) << what << ": the method ran after the fault";

      bool seen_fault = false;
      int unlimited_hold_cycles = 0;
      for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const auto& x = run.samples[k];
        const bool after = x.t >= c.latched_at - test::kTimeTol;
        // what reaches the robot is finite and within the limits, per joint, exactly (the
        // step as the guard computes it: rate times period in double)
        ASSERT_TRUE(x.tau.allFinite()) << what << " t = " << x.t;
        for (int i = 0; i < 2; ++i) {
          ASSERT_LE(std::abs(x.tau(i)), limits.max_torque(i)) << what << " t = " << x.t << " joint " << i;
          if (k > 0) {
            ASSERT_LE(std::abs(x.tau(i) - run.samples[k - 1].tau(i)), limits.max_torque_rate(i) * limits.control_period)
                << what << " t = " << x.t << " joint " << i;
          }
        }
        if (!after) {
          // before the fault can be seen (a stuck or stale reading looks valid at first), no hold;
          // before the onset, the run is the fault-free guarded run bit for bit
          ASSERT_FALSE(x.guard.holding) << what << " t = " << x.t;
          if (x.t < 1.0 - test::kTimeTol) {
            ASSERT_EQ(x.tau, reference.samples[k].tau) << what << " t = " << x.t;
          }
          continue;
        }
        if (!x.controller_called) continue;  // the driver dropped this cycle: nothing ran
        seen_fault = true;
        ASSERT_TRUE(x.guard.holding) << what << " t = " << x.t;
        ASSERT_EQ(x.guard.fault, c.expected) << what << " t = " << x.t;
        // in every held cycle in which no limit acted, the torque is the hold exactly: damping
        // on the measured velocity, zero while the measurement is stale
        if (x.guard.rate_limited == 0 && x.guard.torque_limited == 0) {
          // (the hold damps the velocity the guard was given: none while it is stale or NaN)
          const bool trusted = std::string(c.kind) != "stale" && !(std::string(c.kind) == "nan_velocity" && x.fault_injected);
          const Eigen::Vector2d hold = trusted ? Eigen::Vector2d(-limits.hold_damping.cwiseProduct(x.qdot)) : Eigen::Vector2d::Zero();
          ASSERT_LT((x.tau - hold).norm(), test::kHandLawAbsTol) << what << " t = " << x.t;
          ++unlimited_hold_cycles;
        }
      }
      EXPECT_TRUE(seen_fault) << what;
      EXPECT_GT(unlimited_hold_cycles, 1000) << what << ": the hold never got through the limits";
    }
  }
}

TEST_P(GuardInTheLoop, UnderLibfrankaLimitsTheLimitersActAndBindExactly) {
  // the fault-free task under libfranka's limits, and under a tight torque limit: the limiters
  // act on hundreds of cycles, and every applied torque is within them exactly, per joint
  for (const auto& [max_torque, expect_torque_limited] : {std::pair{87.0, false}, std::pair{20.0, true}}) {
    RobotScenario s = guarded({{"guard.max_torque", yaml_text(max_torque)}, {"guard.max_torque_rate", "1000"}});
    const GuardParams limits = scenario_guard_params(s);
    const auto run = run_robot_scenario(s, GetParam());
    ASSERT_FALSE(run.metrics.diverged);
    EXPECT_EQ(run.metrics.fault, "none");
    EXPECT_GT(run.metrics.rate_limited_cycles, 100) << max_torque;
    EXPECT_EQ(run.metrics.torque_limited_cycles > 0, expect_torque_limited) << max_torque;
    int rate_bound = 0, torque_bound = 0;
    for (std::size_t k = 1; k < run.samples.size(); ++k) {
      const auto& x = run.samples[k];
      for (int i = 0; i < 2; ++i) {
        const double step = std::abs(x.tau(i) - run.samples[k - 1].tau(i));
        ASSERT_LE(std::abs(x.tau(i)), limits.max_torque(i)) << "t = " << x.t;
        ASSERT_LE(step, limits.max_torque_rate(i) * limits.control_period) << "t = " << x.t;
        // where the guard says it limited, the torque sits on the limit it names
        if (x.guard.rate_limited & (1u << i)) rate_bound += step >= limits.max_torque_rate(i) * limits.control_period * (1 - test::kRoundoffTol);
        if (x.guard.torque_limited & (1u << i) && !(x.guard.rate_limited & (1u << i))) {
          ASSERT_EQ(std::abs(x.tau(i)), limits.max_torque(i)) << "t = " << x.t;
          ++torque_bound;
        }
      }
    }
    EXPECT_GT(rate_bound, 100) << max_torque;
    EXPECT_EQ(torque_bound > 0, expect_torque_limited) << max_torque;
    EXPECT_LE(run.metrics.peak_torque_rate, 1000.0 * (1.0 + test::kRoundoffTol));
  }
}

TEST_P(GuardInTheLoop, WithoutFaultsTheGuardedRunIsTheUnguardedRunBitForBit) {
  RobotScenario s = guarded();
  const auto with = run_robot_scenario(s, GetParam());
  s.guard_enabled = false;
  const auto without = run_robot_scenario(s, GetParam());
  ASSERT_EQ(with.samples.size(), without.samples.size());
  for (std::size_t k = 0; k < with.samples.size(); ++k) {
    ASSERT_EQ(with.samples[k].tau, without.samples[k].tau) << k;
    ASSERT_EQ(with.samples[k].q, without.samples[k].q) << k;
  }
  EXPECT_EQ(with.metrics.fault, "none");
  EXPECT_EQ(with.metrics.torque_limited_cycles + with.metrics.rate_limited_cycles, 0);
}

TEST_P(GuardInTheLoop, UnguardedANanForceReadingReachesTheRobot) {
  // the counterfactual: the same NaN without the guard is a non-finite torque
  RobotScenario s = guarded({{"fault.kind", "nan_force"}, {"fault.time", "1"}});
  s.guard_enabled = false;
  const auto run = run_robot_scenario(s, GetParam());
  EXPECT_TRUE(run.metrics.diverged);
  EXPECT_NEAR(run.metrics.diverged_at, 1.0, test::kTimeTol);
  EXPECT_EQ(run.metrics.status, "diverged: non-finite state or torque");
}

TEST_P(GuardInTheLoop, TheReferenceHoldIsASpringToTheLastSafeConfiguration) {
  const auto run_with = [&](const char* hold) {
    return run_robot_scenario(guarded({{"fault.kind", "nan_force"}, {"guard.hold", hold}, {"guard.hold_stiffness", "2000"}}),
                      GetParam());
  };
  const auto spring = run_with("reference");
  const auto damping = run_with("damping");
  const RobotScenario s = guarded({{"guard.hold_stiffness", "2000"}});
  const std::size_t onset = 1000;  // t = 1 s
  ASSERT_NEAR(spring.samples[onset].t, 1.0, test::kTimeTol);
  ASSERT_EQ(spring.metrics.fault, "non_finite_force");
  // q_hold: the last safe joint reference (PB-IC, IM-IC) or the last valid measured q (DB-IC)
  const auto& before = spring.samples[onset - 1];
  const Eigen::Vector2d q_hold = before.q_d.allFinite() ? before.q_d : before.q;
  for (std::size_t k = onset + 20; k < spring.samples.size(); ++k) {
    const auto& x = spring.samples[k];
    const Eigen::Vector2d expected =
        s.guard.hold_stiffness.cwiseProduct(q_hold - x.q) - s.guard.hold_damping.cwiseProduct(x.qdot);
    ASSERT_LT((x.tau - expected).norm(), test::kHandLawAbsTol) << "t = " << x.t;
  }
  // and it keeps the arm where it was, while the damping hold lets the wall push it away
  const auto drift = [&](const SimulationResult& r) { return (r.samples.back().x - r.samples[onset].x).norm(); };
  EXPECT_LT(drift(spring), 0.2 * drift(damping)) << drift(spring) << " vs " << drift(damping);
}

TEST_P(GuardInTheLoop, AFaultedRunIsDeterministic) {
  for (const char* kind : {"stuck_force", "stale"}) {
    const RobotScenario s = guarded({{"fault.kind", kind}, {"simulation.duration", "1.5"}});
    const auto a = run_robot_scenario(s, GetParam());
    const auto b = run_robot_scenario(s, GetParam());
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      ASSERT_EQ(a.samples[k].tau, b.samples[k].tau) << kind << " " << k;
      ASSERT_EQ(a.samples[k].q, b.samples[k].q) << kind << " " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, GuardInTheLoop, ::testing::ValuesIn(kAllMethods),
                         [](const ::testing::TestParamInfo<Method>& info) { return std::string(method_key(info.param)); });

}  // namespace
}  // namespace impctl
