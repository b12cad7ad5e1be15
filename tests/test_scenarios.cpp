// The shipped scenarios (configs/paper-2d-*.yaml): the paper's claims as impctl reproduces
// them (docs/reproduction.md states the same), and regression of every metric.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "impctl/control/commanded_trajectory.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

std::string config(const std::string& name) { return std::string(IMPCTL_SOURCE_DIR) + "/configs/" + name; }

PlanarScenario load(const std::string& name, const std::vector<yaml::Override>& overrides = {}) {
  const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_file(config(name)).load(overrides);
  EXPECT_TRUE(r.ok()) << name << ": " << (r.errors.empty() ? "" : r.errors.front().message());
  return r.scenario;
}

RunMetrics metrics(const PlanarScenario& s, Method m) { return run_planar(s, m).metrics; }

// What a robot's planner does: before each cycle it commands x_0(t), xdot_0(t) into a
// CommandedTrajectory. Fed the task's own x_0(t), a controller made on it is the scenario's.
class Commanding final : public ImpedanceController {
 public:
  Commanding(const ImpedanceController& inner, CommandedTrajectory& commanded, const VirtualTrajectory& source)
      : inner_(inner), commanded_(commanded), source_(source) {}
  Method method() const noexcept override { return inner_.method(); }
  const RobotModel& model() const noexcept override { return inner_.model(); }
  const TaskAxes& task_axes() const noexcept override { return inner_.task_axes(); }
  void reset(const ControllerInput& in, ControllerData& data) const noexcept override {
    command(in.t);
    inner_.reset(in, data);
  }
  void update(const ControllerInput& in, ControllerData& data, ControllerOutput& out) const noexcept override {
    command(in.t);
    inner_.update(in, data, out);
  }

 private:
  void command(double t) const noexcept {
    TaskVector x0, xdot0;
    source_.sample(t, x0, xdot0);
    commanded_.set(x0, xdot0);
  }
  const ImpedanceController& inner_;
  CommandedTrajectory& commanded_;
  const VirtualTrajectory& source_;
};

TEST(Scenarios, ACommandedX0FedTheTasksOwnIsTheScenariosRun) {
  const PlanarScenario s = load("paper-2d-nominal.yaml");
  const ContactTaskTrajectory task(s.task);
  for (Method m : kAllMethods) {
    CommandedTrajectory commanded(TaskVector::Zero(2));  // far from the task: any x_0 left unfed would show
    const PlanarController made(s, m, &commanded);
    const Commanding planner(made.controller(), commanded, task);
    const RunMetrics a = run_planar(s, planner).metrics, b = metrics(s, m);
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
  EXPECT_EQ(yaml::to_yaml(load("paper-2d-nominal.yaml")), yaml::to_yaml(PlanarScenario::paper_nominal()));
  // and to_yaml reads back to itself
  const std::string text = yaml::to_yaml(load("paper-2d-double-load.yaml"));
  const auto again = yaml::ScenarioSource::from_string(text).load();
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(yaml::to_yaml(again.scenario), text);
}

TEST(Scenarios, Fig5TheModelKeepsContactAndSettlesOnTheForce) {
  for (const char* name : {"paper-2d-nominal.yaml", "paper-2d-double-stiffness.yaml"}) {
    const PlanarScenario s = load(name);
    const RunMetrics m = metrics(s, Method::kDynamicsBased);
    EXPECT_EQ(m.model_contact_losses, 0) << name;
    const double km = s.impedance.stiffness(0, 0), ke = s.wall.stiffness;
    const double expected = km * ke / (km + ke) * (s.task.x_inside - s.wall.point.x());
    EXPECT_NEAR(m.model_steady_force, expected, test::kSteadyForceRelTol * expected) << name;
  }
}

TEST(Scenarios, AsPrintedNoControllerLosesContact) {
  // with the paper's parameters and impctl's choices, none of Figs. 7 and 9's failures appear
  for (const char* name : {"paper-2d-nominal.yaml", "paper-2d-double-load.yaml", "paper-2d-double-stiffness.yaml"}) {
    const PlanarScenario s = load(name);
    for (Method m : kAllMethods) {
      const RunMetrics r = metrics(s, m);
      EXPECT_EQ(r.contact_losses, 0) << name << " " << method_name(m);
      EXPECT_FALSE(r.diverged) << name << " " << method_name(m);
    }
  }
}

TEST(Scenarios, Figs6And7DoubleLoadWithAFastApproach) {
  const PlanarScenario s = load("paper-2d-double-load-fast-approach.yaml");
  const RunMetrics db = metrics(s, Method::kDynamicsBased);
  const RunMetrics im = metrics(s, Method::kInstantaneousModel);
  EXPECT_GT(db.contact_losses, 0);        // Fig. 7: DB-IC loses contact for a while
  EXPECT_GT(db.time_out_of_contact, 0.02);
  EXPECT_EQ(im.contact_losses, 0);        // Fig. 6: IM-IC keeps contact
  EXPECT_EQ(db.model_contact_losses, 0);  // the model itself keeps it
  // with Delta t = the 1 ms control period IM-IC is DB-IC, and loses contact too
  PlanarScenario short_step = s;
  short_step.im_step = 0.0;
  const RunMetrics im_1ms = metrics(short_step, Method::kInstantaneousModel);
  EXPECT_GT(im_1ms.contact_losses, 0);
  EXPECT_NEAR(im_1ms.rms_impedance_error, db.rms_impedance_error, 0.15 * db.rms_impedance_error);
}

TEST(Scenarios, Figs8And9StiffWallWithAServoInnerLoop) {
  const PlanarScenario s = load("paper-2d-double-stiffness-servo.yaml");
  const RunMetrics pb = metrics(s, Method::kPositionBased);
  const RunMetrics im = metrics(s, Method::kInstantaneousModel);
  EXPECT_GE(pb.contact_losses, 3);  // Fig. 9: repeated make-and-break
  EXPECT_EQ(im.contact_losses, 0);  // Fig. 8: IM-IC keeps contact
  // the make-and-break grows with the wall's stiffness
  PlanarScenario nominal_wall = s;
  nominal_wall.wall.stiffness = 1e5;
  PlanarScenario stiffer = s;
  stiffer.wall.stiffness = 4e5;
  const RunMetrics pb_soft = metrics(nominal_wall, Method::kPositionBased);
  const RunMetrics pb_hard = metrics(stiffer, Method::kPositionBased);
  EXPECT_LT(pb_soft.contact_losses, pb.contact_losses);
  EXPECT_LT(pb.contact_losses, pb_hard.contact_losses);
  EXPECT_LT(pb_soft.time_out_of_contact, pb.time_out_of_contact);
}

TEST(Scenarios, Deterministic) {
  const PlanarScenario s = load("paper-2d-double-load.yaml");
  const auto a = run_planar(s, Method::kPositionBased);
  const auto b = run_planar(s, Method::kPositionBased);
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
    const PlanarScenario s = load(file);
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
      near(r.model_peak_force, "model_peak_force");
      EXPECT_EQ(r.contact_losses, g["contact_losses"].get<int>()) << what;
      EXPECT_EQ(r.diverged, g["diverged"].get<bool>()) << what;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);  // five scenarios, three controllers
}

TEST(ScenarioConfig, EveryProblemNamedAtOnce) {
  const auto r = yaml::ScenarioSource::from_string(R"(
impedance: {mass: [[1, 2], [2, 1]], stiffness: [1, -1]}
simulation: {control_period: 0.00125, plant_step: 1e-3}
wall: {normal: [1, 1], stiffnes: 3}
robot: {link1_mass: -2}
pb: {acceleration_feedforward: maybe}
start: {elbow: sideways}
)").load();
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
  const auto r = yaml::ScenarioSource::from_string("task: {x_outside: 0.9}\nwall: {point: [1.0, 0]}\n").load();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors.back().field, "task");
  EXPECT_NE(r.errors.back().message().find("reachable"), std::string::npos);
}

}  // namespace
}  // namespace impctl
