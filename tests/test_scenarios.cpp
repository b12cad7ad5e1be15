// The shipped scenarios (configs/paper-2d-*.yaml): the paper's claims as impctl reproduces
// them (docs/reproduction.md states the same), and regression of every metric.
#include <gtest/gtest.h>

#include <limits>

#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>

#include "two_link_arms.hpp"
#include "impctl/control/commanded_trajectory.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "config_text.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

std::string config(const std::string& name) { return std::string(IMPCTL_SOURCE_DIR) + "/configs/" + name; }

RobotScenario load(const std::string& name, const std::vector<yaml::Override>& overrides = {}) {
  const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_file(config(name)).load(overrides);
  EXPECT_TRUE(r.ok()) << name << ": " << (r.errors.empty() ? "" : r.errors.front().message());
  return r.scenario;
}

RunMetrics metrics(const RobotScenario& s, Method m) { return run_robot_scenario(s, m).metrics; }

// What a robot's planner does: before each cycle it commands x_0(t), xdot_0(t) into a
// CommandedTrajectory. Fed the task's own x_0(t), a controller made on it is the scenario's.
class Commanding final : public ControllerWrapper {
 public:
  Commanding(const ImpedanceController& inner, CommandedTrajectory& commanded, const VirtualTrajectory& source)
      : ControllerWrapper(inner), commanded_(commanded), source_(source) {}
  // the wrapped controller's data is in this wrapper's (the inner refuses any other)
  void do_reset(const ControllerInput& in, ControllerData& data) const noexcept override {
    command(in.t);
    inner_.reset(in, inner_data(data));
  }
  void do_update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override {
    command(in.t);
    inner_.update(in, inner_data(data), out);
  }

 private:
  void command(double t) const noexcept {
    TaskVector x0, xdot0;
    source_.sample(t, x0, xdot0);
    commanded_.set(x0, xdot0);
  }
  CommandedTrajectory& commanded_;
  const VirtualTrajectory& source_;
};

TEST(Scenarios, ACommandedX0FedTheTasksOwnIsTheScenariosRun) {
  const RobotScenario s = load("paper-2d-nominal.yaml");
  const WallSlideTrajectory task = scenario_trajectory(s);
  for (Method m : kAllMethods) {
    CommandedTrajectory commanded(TaskVector::Zero(2));  // far from the task: any x_0 left unfed would show
    const RobotController made(s, m, &commanded);
    const Commanding planner(made.controller(), commanded, task);
    const RunMetrics a = run_robot_scenario(s, planner).metrics, b = metrics(s, m);
    EXPECT_EQ(a.rms_impedance_error, b.rms_impedance_error) << method_name(m);
    EXPECT_EQ(a.peak_impedance_error, b.peak_impedance_error) << method_name(m);
    EXPECT_EQ(a.contact_losses, b.contact_losses) << method_name(m);
    EXPECT_EQ(a.peak_force, b.peak_force) << method_name(m);
    EXPECT_EQ(a.steady_force, b.steady_force) << method_name(m);
    EXPECT_EQ(a.time_out_of_contact, b.time_out_of_contact) << method_name(m);
    EXPECT_GT(a.steady_force, 100.0) << method_name(m);  // it pressed on the wall: x_0 was the task's
  }
}

TEST(Scenarios, NominalFileIsTheBuiltInScenario) {
  EXPECT_EQ(yaml::to_yaml(load("paper-2d-nominal.yaml")), yaml::to_yaml(RobotScenario::paper_nominal()));
  // and to_yaml reads back to itself
  const std::string text = yaml::to_yaml(load("paper-2d-double-load.yaml"));
  const auto again = yaml::ScenarioSource::from_string(text).load();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(yaml::to_yaml(again.scenario), text);
}

TEST(Scenarios, Fig5TheModelKeepsContactAndSettlesOnTheForce) {
  for (const char* name : {"paper-2d-nominal.yaml", "paper-2d-double-stiffness.yaml"}) {
    const RobotScenario s = load(name);
    const RunMetrics m = metrics(s, Method::kDynamicsBased);
    EXPECT_EQ(m.ideal_contact_losses, 0) << name;
    const double km = s.impedance.stiffness(0, 0), ke = s.wall.stiffness;
    const double expected = km * ke / (km + ke) * (s.task.depth);
    EXPECT_NEAR(m.ideal_steady_force, expected, test::kSteadyForceRelTol * expected) << name;
  }
}

TEST(Scenarios, AsPrintedNoControllerLosesContact) {
  // with the paper's parameters and impctl's choices, none of Figs. 7 and 9's failures appear
  for (const char* name : {"paper-2d-nominal.yaml", "paper-2d-double-load.yaml", "paper-2d-double-stiffness.yaml"}) {
    const RobotScenario s = load(name);
    for (Method m : kAllMethods) {
      const RunMetrics r = metrics(s, m);
      EXPECT_EQ(r.contact_losses, 0) << name << " " << method_name(m);
      EXPECT_FALSE(r.diverged) << name << " " << method_name(m);
    }
  }
}

TEST(Scenarios, Figs6And7DoubleLoadWithAFastApproach) {
  const RobotScenario s = load("paper-2d-double-load-fast-approach.yaml");
  const RunMetrics db = metrics(s, Method::kDynamicsBased);
  const RunMetrics im = metrics(s, Method::kInstantaneousModel);
  EXPECT_GT(db.contact_losses, 0);        // Fig. 7: DB-IC loses contact for a while
  EXPECT_GT(db.time_out_of_contact, 0.02);
  EXPECT_EQ(im.contact_losses, 0);        // Fig. 6: IM-IC keeps contact
  EXPECT_EQ(db.ideal_contact_losses, 0);  // the model itself keeps it
  // with Delta t = the 1 ms control period IM-IC is DB-IC, and loses contact too
  RobotScenario short_step = s;
  short_step.im_step = 0.0;
  const RunMetrics im_1ms = metrics(short_step, Method::kInstantaneousModel);
  EXPECT_GT(im_1ms.contact_losses, 0);
  EXPECT_NEAR(im_1ms.rms_impedance_error, db.rms_impedance_error, 0.15 * db.rms_impedance_error);
}

TEST(Scenarios, Figs8And9StiffWallWithAServoInnerLoop) {
  const RobotScenario s = load("paper-2d-double-stiffness-servo.yaml");
  const RunMetrics pb = metrics(s, Method::kPositionBased);
  const RunMetrics im = metrics(s, Method::kInstantaneousModel);
  EXPECT_GE(pb.contact_losses, 3);  // Fig. 9: repeated make-and-break
  EXPECT_EQ(im.contact_losses, 0);  // Fig. 8: IM-IC keeps contact
  // the make-and-break grows with the wall's stiffness
  RobotScenario nominal_wall = s;
  nominal_wall.wall.stiffness = 1e5;
  RobotScenario stiffer = s;
  stiffer.wall.stiffness = 4e5;
  const RunMetrics pb_soft = metrics(nominal_wall, Method::kPositionBased);
  const RunMetrics pb_hard = metrics(stiffer, Method::kPositionBased);
  EXPECT_LT(pb_soft.contact_losses, pb.contact_losses);
  EXPECT_LT(pb.contact_losses, pb_hard.contact_losses);
  EXPECT_LT(pb_soft.time_out_of_contact, pb.time_out_of_contact);
}

TEST(Scenarios, Deterministic) {
  const RobotScenario s = load("paper-2d-double-load.yaml");
  const auto a = run_robot_scenario(s, Method::kPositionBased);
  const auto b = run_robot_scenario(s, Method::kPositionBased);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].q, b.samples[i].q) << i;
    ASSERT_EQ(a.samples[i].tau, b.samples[i].tau) << i;
  }
}

// Golden metrics: tests/golden/scenario-metrics.json, written by tools/update-golden.sh from
// `impctl simulate --json` for each configs/paper-2d-*.yaml. Regenerated only on purpose.
// Tolerances: counts exact; continuous metrics 1e-6 relative (+1e-9 absolute): the runs are
// deterministic, the margin only absorbs a different compiler's rounding.
TEST(Scenarios, RegressionAgainstGoldenMetrics) {
  std::ifstream in(std::string(IMPCTL_SOURCE_DIR) + "/tests/golden/scenario-metrics.json");
  ASSERT_TRUE(in) << "tests/golden/scenario-metrics.json is missing";
  const nlohmann::json golden = nlohmann::json::parse(in);
  int checked = 0;
  for (const auto& [file, runs] : golden.items()) {
    const RobotScenario s = load(file);
    for (const auto& run : runs) {
      const Method m = *method_from_key(run["key"].get<std::string>());
      const RunMetrics r = metrics(s, m);
      const auto& g = run["metrics"];
      const std::string what = file + " " + std::string(method_name(m));
      const auto near = [&](double got, const char* key) {
        const double want = g[key].get<double>();
        EXPECT_NEAR(got, want, test::kGoldenRelTol * std::abs(want) + test::kNumericAbsTol) << what << " " << key;
      };
      near(r.rms_impedance_error, "rms_impedance_error");
      near(r.peak_impedance_error, "peak_impedance_error");
      near(r.time_out_of_contact, "time_out_of_contact");
      near(r.peak_force, "peak_force");
      near(r.steady_force, "steady_force");
      near(r.ideal_peak_force, "model_peak_force");
      EXPECT_EQ(r.contact_losses, g["contact_losses"].get<int>()) << what;
      EXPECT_EQ(r.diverged, g["diverged"].get<bool>()) << what;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);  // five scenarios, three controllers
}

// pb.model_integration and im.predictor (exact in every shipped config but the 1-D one) reach the
// controllers: for each scheme, the scenario's PB-IC and IM-IC command what controllers built by
// hand on an ImpedanceModel of that scheme command, cycle for cycle, and the four schemes command
// four different references (so a key that did not arrive, or arrived as another scheme, fails).
// (IM-IC at Delta t = 4 ms, where the schemes differ by more than 1e-9 rad.)
TEST(ScenarioConfig, TheIntegrationKeysReachTheControllers) {
  ControllerInput in(2, 2);
  in.q = Eigen::Vector2d(0.3, 1.4);
  in.qdot = Eigen::Vector2d(0.5, -0.8);
  in.F_int_W = Eigen::Vector2d(40.0, -7.0);
  in.t = 0.7;
  const auto three_cycles = [&](const ImpedanceController& c) {
    ControllerData data = c.make_data();
    ControllerOutput out = c.make_output();
    c.reset(in, data);
    ControllerInput next = in;
    for (int k = 0; k < 3; ++k, next.t += 1e-3) c.update(next, data, out);
    return Eigen::Vector2d(out.q_d);
  };
  std::vector<Eigen::Vector2d> pb_refs, im_refs;
  for (const char* key : {"exact", "rk4", "semi_implicit_euler", "euler"}) {
    const RobotScenario s = load("paper-2d-nominal.yaml", {{"pb.model_integration", key}, {"im.predictor", key},
                                                            {"im.integration_step", "0.004"}});
    const IntegrationScheme scheme = *scheme_from_key(key);
    const RobotController pb(s, Method::kPositionBased), im(s, Method::kInstantaneousModel);
    const PlanarTwoLinkModel belief(test::believed_arm(s));
    const TaskAxes axes = TaskAxes::planar_xy();
    const WallSlideTrajectory task = scenario_trajectory(s);
    const PdInverseDynamicsLoop pb_loop(s.pb_loop), im_loop(s.im_loop);
    const ImpedanceModel pb_model(s.impedance, s.simulation.control_period, scheme), im_model(s.impedance, 0.004, scheme);
    const PositionBasedController pb_hand(belief, axes, pb_model, task, pb_loop, s.jacobian_damping);
    const InstantaneousModelController im_hand(belief, axes, im_model, task, im_loop, s.jacobian_damping);
    pb_refs.push_back(three_cycles(pb.method()));
    im_refs.push_back(three_cycles(im.method()));
    EXPECT_EQ(pb_refs.back(), three_cycles(pb_hand)) << key;  // the same arithmetic: bit for bit
    EXPECT_EQ(im_refs.back(), three_cycles(im_hand)) << key;
  }
  for (std::size_t a = 0; a < pb_refs.size(); ++a) {
    for (std::size_t b = a + 1; b < pb_refs.size(); ++b) {
      // (PB-IC's rk4 and exact differ by 1e-11 rad after three 1 ms steps: RK4's local error)
      EXPECT_NE(pb_refs[a], pb_refs[b]) << a << " " << b;
      EXPECT_GT((im_refs[a] - im_refs[b]).norm(), 1e-9) << a << " " << b;
    }
  }
}

// The planar controller_model.* keys (none set by a shipped config but end_mass): each sets its
// own parameter of the controllers' belief to its value and leaves the true arm's alone
TEST(ScenarioConfig, EachControllerModelKeySetsTheBeliefAlone) {
  const RobotScenario base = load("paper-2d-nominal.yaml");
  struct Key {
    const char* name;
    double PlanarTwoLinkParams::*field;
    double value;
  };
  const Key keys[] = {{"link1_length", &PlanarTwoLinkParams::link1_length, 0.41},
                      {"link2_length", &PlanarTwoLinkParams::link2_length, 0.31},
                      {"link1_mass", &PlanarTwoLinkParams::link1_mass, 8.5},
                      {"link2_mass", &PlanarTwoLinkParams::link2_mass, 5.5},
                      {"end_mass", &PlanarTwoLinkParams::end_mass, 4.5},
                      {"link1_com_ratio", &PlanarTwoLinkParams::link1_com_ratio, 0.45},
                      {"link2_com_ratio", &PlanarTwoLinkParams::link2_com_ratio, 0.55},
                      {"link1_gyration_ratio", &PlanarTwoLinkParams::link1_gyration_ratio, 0.3},
                      {"link2_gyration_ratio", &PlanarTwoLinkParams::link2_gyration_ratio, 0.25}};
  for (const Key& k : keys) {
    const RobotScenario s = load("paper-2d-nominal.yaml", {{std::string("controller_model.") + k.name, format_number(k.value)}});
    EXPECT_EQ(test::believed_arm(s).*k.field, k.value) << k.name;
    EXPECT_EQ(test::true_arm(s).*k.field, test::true_arm(base).*k.field) << k.name;
    for (const Key& other : keys) {
      if (other.field != k.field) {
        EXPECT_EQ(test::believed_arm(s).*other.field, test::believed_arm(base).*other.field) << k.name;
      }
    }
  }
  const RobotScenario g = load("paper-2d-nominal.yaml", {{"controller_model.gravity", "[0, -9.81]"}});
  EXPECT_EQ(test::believed_arm(g).gravity, Eigen::Vector2d(0.0, -9.81));
  EXPECT_EQ(test::true_arm(g).gravity, test::true_arm(base).gravity);
  // robot.gravity sets the true arm's, and the belief starts as the true arm
  const RobotScenario r = load("paper-2d-nominal.yaml", {{"robot.gravity", "[0, -9.81]"}});
  EXPECT_EQ(test::true_arm(r).gravity, Eigen::Vector2d(0.0, -9.81));
  EXPECT_EQ(test::believed_arm(r).gravity, Eigen::Vector2d(0.0, -9.81));
}

// The sensor keys (off in every shipped config) reach the run's sensor, checked on the run's own
// samples against the sensor's definition (force_sensor.hpp): the measurement is the true force
// delayed by sensor.delay_samples, low-passed by y += alpha (u - y) with alpha = 1 - exp(-2 pi f_c
// dt) at sensor.cutoff_hz, and noisy by sensor.noise_std (the sample standard deviation, seeded
// by sensor.seed)
TEST(ScenarioConfig, TheSensorKeysReachTheRunsSensor) {
  const auto run = [](const std::vector<yaml::Override>& o) {
    return run_robot_scenario(load("paper-2d-nominal.yaml", o), Method::kDynamicsBased).samples;
  };
  const auto delayed = run({{"sensor.delay_samples", "3"}});
  ASSERT_GT(delayed.size(), 1000u);
  for (std::size_t k = 3; k < delayed.size(); ++k) ASSERT_EQ(delayed[k].force_measured, delayed[k - 3].force) << k;

  const auto filtered = run({{"sensor.cutoff_hz", "50"}});
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 50.0 * 1e-3);
  for (std::size_t k = 1; k < filtered.size(); ++k) {
    const Eigen::Vector2d y = filtered[k - 1].force_measured + alpha * (filtered[k].force - filtered[k - 1].force_measured);
    ASSERT_LT((filtered[k].force_measured - y).norm(), 1e-9 * (1.0 + filtered[k].force.norm())) << k;
  }

  const auto noisy = run({{"sensor.noise_std", "2"}, {"sensor.seed", "7"}});
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (const auto& x : noisy) {
    for (int i = 0; i < 2; ++i, ++n) {
      const double e = x.force_measured(i) - x.force(i);
      sum += e;
      sum2 += e * e;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 2.0, 0.1) << n;  // 8002 draws: the estimate's own spread is 2 / sqrt(2 n) = 0.016
  EXPECT_NEAR(mean, 0.0, 0.1);
  const auto other_seed = run({{"sensor.noise_std", "2"}, {"sensor.seed", "8"}});
  EXPECT_NE(other_seed[500].force_measured - other_seed[500].force, noisy[500].force_measured - noisy[500].force);
}

// start.x's y (0 in every shipped config): x_0 rests at start.x, slides task.slide_length along
// task.slide_direction at slide_length / (period / 2) inside the wall, task.depth beyond it, and
// back outside (Fig. 4)
TEST(ScenarioConfig, TheTaskStartsAtStartX) {
  const RobotScenario s = load("paper-2d-nominal.yaml", {{"start.x", "[0.45, 0.05]"}});
  const WallSlideTrajectory task = scenario_trajectory(s);
  TaskVector x0, xd0;
  task.sample(0.0, x0, xd0);
  EXPECT_EQ(x0, Eigen::Vector2d(0.45, 0.05));
  task.sample(0.1 + 0.5, x0, xd0);  // half-way up: speed 0.2 m / 1 s
  EXPECT_NEAR(x0(1), 0.05 + 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(xd0(1), 0.2, 1e-12);
  EXPECT_NEAR(x0(0), 0.5 + 0.005, 1e-15);  // task.depth beyond the wall
  task.sample(0.1 + 2.0 - 1e-9, x0, xd0);  // the end of the way down
  EXPECT_NEAR(x0(1), 0.05, 1e-9);
  EXPECT_NEAR(xd0(1), -0.2, 1e-12);
  EXPECT_EQ(x0(0), 0.45);
  const IkResult start = start_configuration(s);
  ASSERT_EQ(start.status, IkStatus::kOk);
  EXPECT_LT((PlanarTwoLink(test::true_arm(s)).forward_kinematics(start.q) - Eigen::Vector2d(0.45, 0.05)).norm(), 1e-9);
}

// start.elbow (up in every shipped config): down starts the arm on the other branch at the same
// end-effector position, x_0(0) (the closed-form forward kinematics, independent of the IK)
TEST(ScenarioConfig, TheElbowDownStartIsTheOtherBranchAtTheSamePoint) {
  const RobotScenario up = load("paper-2d-nominal.yaml"), down = load("paper-2d-nominal.yaml", {{"start.elbow", "down"}});
  const IkResult a = start_configuration(up), b = start_configuration(down);
  ASSERT_EQ(a.status, IkStatus::kOk);
  ASSERT_EQ(b.status, IkStatus::kOk);
  EXPECT_LT(a.q(1), 0.0);
  EXPECT_GT(b.q(1), 0.0);
  const PlanarTwoLink arm(test::true_arm(up));
  EXPECT_LT((arm.forward_kinematics(a.q) - arm.forward_kinematics(b.q)).norm(), 1e-9);
  EXPECT_NEAR((arm.forward_kinematics(b.q) - Eigen::Vector2d((*up.x_start)(0), (*up.x_start)(1))).norm(), 0.0, 1e-9);
  // the two branches are mirror images about the line from the base to the point, at phi:
  // q1 + q1' = 2 phi and q2' = -q2
  EXPECT_NEAR(a.q(0) + b.q(0), 2.0 * std::atan2((*up.x_start)(1), (*up.x_start)(0)), 1e-9);
  EXPECT_NEAR(a.q(1), -b.q(1), 1e-9);
}

// A run's status is "ok" only when it is: a latched guard fault and a run far from the ideal
// impedance say so, with the number and the bound (simulation.max_model_error); the metrics are
// the same whatever the bound (it only names what they show).
TEST(RunStatus, OkOnlyWithoutAFaultAndNearTheModel) {
  const RobotScenario nominal = load("paper-2d-nominal.yaml");
  for (Method m : kAllMethods) {
    const RunMetrics ok = metrics(nominal, m);
    EXPECT_EQ(ok.status, "ok") << method_key(m);
    // a bound below this run's peak error: the same run, far from the model
    RobotScenario tight = nominal;
    tight.simulation.max_model_error = 0.5 * ok.peak_impedance_error;
    const RunMetrics far = metrics(tight, m);
    EXPECT_EQ(far.status, "far from the model: peak error " + format_number(ok.peak_impedance_error) +
                              " m above simulation.max_model_error = " + format_number(tight.simulation.max_model_error) + " m")
        << method_key(m);
    EXPECT_EQ(far.rms_impedance_error, ok.rms_impedance_error);
    EXPECT_TRUE(ran_to_the_end(far.status));
    // at the bound exactly: still ok (the bound is the largest peak that is)
    tight.simulation.max_model_error = ok.peak_impedance_error;
    EXPECT_EQ(metrics(tight, m).status, "ok") << method_key(m);
  }
  // the guard holds on a NaN force injected at 1 s: the fault, not "ok"
  const RobotScenario faulted =
      load("guarded-nominal.yaml", {{"fault.kind", "nan_force"}, {"fault.time", "1"}, {"simulation.duration", "1.5"}});
  const RunMetrics f = metrics(faulted, Method::kPositionBased);
  EXPECT_EQ(f.fault, "non_finite_force");
  EXPECT_EQ(f.status, "fault: non_finite_force at " + format_number(f.fault_at) + " s");
  EXPECT_TRUE(ran_to_the_end(f.status));
  EXPECT_NEAR(f.fault_at, 1.0, 1e-9);
}

TEST(RunStatus, SettleStatusKeepsWhatTheRunKnewAndOrdersTheRest) {
  RunMetrics m;
  m.peak_impedance_error = 0.2;
  m.peak_orientation_error = 0.9;
  m.status = "diverged: non-finite state or torque";
  settle_status(m, 0.05, 0.5);
  EXPECT_EQ(m.status, "diverged: non-finite state or torque");
  EXPECT_FALSE(ran_to_the_end(m.status));
  EXPECT_FALSE(ran_to_the_end("stopped at t = 1 s"));
  m.status = "ok";
  m.fault = "torque_rate";
  m.fault_at = 0.25;
  settle_status(m, 0.05, 0.5);
  EXPECT_EQ(m.status, "fault: torque_rate at 0.25 s");  // the fault explains the error
  m.status = "ok";
  m.fault = "none";
  m.peak_impedance_error = 0.01;
  settle_status(m, 0.05, 0.5);
  EXPECT_EQ(m.status, "far from the model: peak orientation error 0.9 rad above "
                      "simulation.max_model_orientation_error = 0.5 rad");
  m.status = "ok";
  m.peak_orientation_error = 0.5;
  settle_status(m, 0.05, 0.5);
  EXPECT_EQ(m.status, "ok");
  m.peak_impedance_error = std::numeric_limits<double>::quiet_NaN();
  settle_status(m, 0.05, 0.5);
  EXPECT_NE(m.status, "ok");  // an error that is not a number is not within the bound
}

// base: a variant is its base file with its own keys over it, key by key; a section that names
// its model (a new arm) replaces the base's; a chain that comes back to a file is refused
TEST(ScenarioConfig, AVariantIsItsBaseWithItsKeysOverIt) {
  const RobotScenario variant = load("paper-2d-double-load.yaml");
  const RobotScenario by_hand = load("paper-2d-nominal.yaml", {{"robot.end_mass", "8"}, {"controller_model.end_mass", "4"}});
  EXPECT_EQ(yaml::to_yaml(variant), yaml::to_yaml(by_hand));
  EXPECT_EQ(test::true_arm(variant).end_mass, 8.0);
  EXPECT_EQ(test::believed_arm(variant).end_mass, 4.0);
  EXPECT_EQ(test::true_arm(variant).link1_length, 0.4);  // the base's robot keys, kept
  // a variant of a variant (fast-approach over double-load over nominal)
  const RobotScenario fast = load("paper-2d-double-load-fast-approach.yaml");
  EXPECT_EQ(test::true_arm(fast).end_mass, 8.0);
  EXPECT_EQ(*fast.x_start, Eigen::Vector2d(0.40, 0.0));
  // a new arm in the variant: the base's closed forms go with the old one
  const std::string urdf = std::string(IMPCTL_SOURCE_DIR) + "/models/two_link.urdf";
  const auto file_arm =
      yaml::ScenarioSource::from_string(test::on_paper_nominal("robot: {model: " + urdf + ", tip: tip}\n")).load();
  ASSERT_TRUE(file_arm.ok()) << file_arm.errors.front().message();
  EXPECT_EQ(two_link_params(file_arm.scenario.robot_model.get()), nullptr);
  // and as an override: --set robot.model drops the closed forms, but not one the user also sets
  const auto overridden = yaml::ScenarioSource::from_file(config("paper-2d-nominal.yaml"))
                              .load({{"robot.model", urdf}, {"robot.tip", "tip"}});
  ASSERT_TRUE(overridden.ok()) << overridden.errors.front().message();
  const auto contradicted = yaml::ScenarioSource::from_file(config("paper-2d-nominal.yaml"))
                                .load({{"robot.model", urdf}, {"robot.tip", "tip"}, {"robot.end_mass", "8"}});
  ASSERT_FALSE(contradicted.ok());
  EXPECT_EQ(contradicted.errors.front().field, "robot.end_mass");
  // the Panda's URDF swapped for its MJCF by overrides: the URDF's tip goes with the URDF, and
  // robot.site names the MJCF's end effector (no `--set robot.tip=` needed to clear it)
  const std::string panda_xml = std::string(IMPCTL_SOURCE_DIR) + "/models/panda.xml";
  const auto mjcf = yaml::ScenarioSource::from_string(test::config_text("configs/panda-wall.yaml"), "panda-wall.yaml")
                        .load({{"robot.model", panda_xml}, {"robot.site", "panda_link8"}});
  ASSERT_TRUE(mjcf.ok()) << mjcf.errors.front().message();
  EXPECT_TRUE(mjcf.scenario.robot_file.tip.empty());
  EXPECT_EQ(mjcf.scenario.robot_file.site, "panda_link8");
  // a cycle, and a base that is not there
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "/cycle_a.yaml") << "base: cycle_b.yaml\n";
  std::ofstream(dir + "/cycle_b.yaml") << "base: cycle_a.yaml\n";
  const auto cycle = yaml::ScenarioSource::from_file(dir + "/cycle_a.yaml").load();
  ASSERT_FALSE(cycle.ok());
  EXPECT_EQ(cycle.errors.front().field, "base");
  EXPECT_NE(cycle.errors.front().message().find("must not lead back"), std::string::npos) << cycle.errors.front().message();
  std::ofstream(dir + "/orphan.yaml") << "base: no_such_file.yaml\n";
  const auto orphan = yaml::ScenarioSource::from_file(dir + "/orphan.yaml").load();
  ASSERT_FALSE(orphan.ok());
  EXPECT_EQ(orphan.errors.front().field, "base");
}

// start.x's seed is start.elbow's or start.q: both given is refused, by start.q (the elbow's seed
// would silently win); without start.elbow, start.q is the seed, and the same branch results
TEST(ScenarioConfig, StartQBesideStartElbowIsRefused) {
  const auto both = yaml::ScenarioSource::from_file(config("paper-2d-nominal.yaml")).load({{"start.q", "[0, -1]"}});
  ASSERT_FALSE(both.ok());
  EXPECT_EQ(both.errors.front().field, "start.q");
  EXPECT_NE(both.errors.front().message().find("conflicts with start.elbow"), std::string::npos) << both.errors.front().message();
  const RobotScenario seeded = load("paper-2d-nominal.yaml", {{"start.elbow", ""}, {"start.q", "[0, -1]"}});
  EXPECT_LT((start_configuration(seeded).q - start_configuration(load("paper-2d-nominal.yaml")).q).norm(), 1e-9);
}

TEST(ScenarioConfig, EveryProblemNamedAtOnce) {
  const auto r = yaml::ScenarioSource::from_string(test::on_paper_nominal(R"(
impedance: {mass: [[1, 2], [2, 1]], stiffness: [1, -1]}
simulation: {control_period: 0.00125, plant_step: 1e-3}
wall: {normal: [1, 1], stiffnes: 3}
robot: {link1_mass: -2}
pb: {acceleration_feedforward: maybe}
start: {elbow: sideways}
)")).load();
  std::string all;
  for (const auto& e : r.errors) all += e.message() + "\n";
  for (const char* field : {"impedance.mass", "impedance.stiffness", "simulation.control_period", "wall.normal",
                            "wall.stiffnes", "robot.link1_mass", "pb.acceleration_feedforward", "start.elbow"}) {
    EXPECT_NE(all.find(std::string(field) + " = "), std::string::npos) << field << "\n" << all;
  }
  EXPECT_NE(all.find("did you mean wall.stiffness?"), std::string::npos) << all;
  EXPECT_NE(all.find("positive definite"), std::string::npos) << all;
  EXPECT_NE(all.find("whole multiple"), std::string::npos) << all;
}

TEST(ScenarioConfig, UnreachableStartPose) {
  const auto r = yaml::ScenarioSource::from_string(test::on_paper_nominal("start: {x: [0.9, 0]}\nwall: {point: [1.0, 0]}\n")).load();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors.back().field, "start.x");
  EXPECT_NE(r.errors.back().message().find("reachable"), std::string::npos);
}

}  // namespace
}  // namespace impctl
