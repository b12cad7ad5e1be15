// Every feature on both kinds of scenario file: an injected measurement fault on the arm's
// scenario as on the planar one (the same keys, the same effect on the measured force, the same
// guard verdict), and the wrist sensor with a tool on the planar arm as on the Panda (it reads
// the weight the controllers do not believe in, by hand in E).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "config_text.hpp"

namespace impctl {
namespace {

using test::config_text;

std::string all(const ParamErrors& errors) {
  std::string text;
  for (const auto& e : errors) text += e.message() + "\n";
  return text;
}

RobotScenario arm_scenario(const std::vector<yaml::Override>& sets) {
  const auto r = yaml::ScenarioSource::from_string(config_text("configs/panda-wall.yaml"), "panda-wall.yaml").load(sets);
  EXPECT_TRUE(r.ok()) << all(r.errors);
  return r.scenario;
}

RobotScenario planar_scenario(const std::vector<yaml::Override>& sets) {
  const auto r = yaml::ScenarioSource::from_string(config_text("configs/paper-2d-nominal.yaml"), "paper-2d-nominal.yaml").load(sets);
  EXPECT_TRUE(r.ok()) << all(r.errors);
  return r.scenario;
}

// force_spike: the measured force is the true one plus the spike in [time, time + duration),
// and the true one elsewhere (both files' sensors are ideal)
void expect_the_spike_and_only_there(const SimulationResult& r, const TaskVector& spike, double from, double to) {
  int inside = 0;
  for (const SimulationSample& s : r.samples) {
    const bool on = s.t >= from - 1e-12 && s.t < to - 1e-12;
    const TaskVector want = on ? TaskVector(s.force + spike) : s.force;
    ASSERT_LT((s.force_measured - want).norm(), 1e-9) << "t = " << s.t << (on ? " (in the fault)" : "");
    inside += on ? 1 : 0;
  }
  EXPECT_EQ(inside, 50);  // 50 ms at 1 kHz
}

TEST(EveryScenario, AFaultIsInjectedOnTheArmsScenarioAsOnThePlanarOne) {
  const std::vector<yaml::Override> fault = {{"simulation.duration", "1.2"}, {"fault.kind", "force_spike"},
                                             {"fault.time", "1.0"}, {"fault.duration", "0.05"}};
  std::vector<yaml::Override> arm_sets = fault, planar_sets = fault;
  arm_sets.push_back({"fault.spike", "[10, -5, 3, 0.5, 0, -0.2]"});
  planar_sets.push_back({"fault.spike", "[10, -5]"});
  const RobotScenario arm = arm_scenario(arm_sets);
  const RobotScenario planar = planar_scenario(planar_sets);
  ASSERT_EQ(arm.fault.kind, SensorFaultKind::kForceSpike);
  expect_the_spike_and_only_there(run_robot_scenario(arm, Method::kDynamicsBased), arm.fault.spike, 1.0, 1.05);
  expect_the_spike_and_only_there(run_robot_scenario(planar, Method::kDynamicsBased), planar.fault.spike, 1.0, 1.05);

  // guarded, the default spike (2e4 N along each coordinate) is out of the sensor's range: the
  // guard latches the same fault at the same instant on both
  std::vector<yaml::Override> guarded = {{"simulation.duration", "1.2"}, {"fault.kind", "force_spike"},
                                         {"fault.time", "1.0"}, {"guard.enabled", "true"}};
  const SimulationResult a = run_robot_scenario(arm_scenario(guarded), Method::kPositionBased);
  const SimulationResult p = run_robot_scenario(planar_scenario(guarded), Method::kPositionBased);
  for (const SimulationResult* r : {&a, &p}) {
    EXPECT_EQ(r->metrics.fault, "force_out_of_range") << r->metrics.status;
    EXPECT_NEAR(r->metrics.fault_at, 1.0, 1e-9);
  }
  // and a spike of the wrong size is refused on the arm's file by name
  arm_sets.back() = {"fault.spike", "[10, -5]"};
  const auto bad = yaml::ScenarioSource::from_string(config_text("configs/panda-wall.yaml"), "panda-wall.yaml").load(arm_sets);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(all(bad.errors).find("fault.spike"), std::string::npos) << all(bad.errors);
}

// the planar arm in a vertical plane with a 2 kg tool whose controllers believe 1 kg: tared at
// the start, the wrist reads in free space the change of the unbelieved weight since the start,
// by hand in S = E (as for the Panda, test_robot_scenario.cpp):
//   env = dG(now) - dG(start),  dG = [R^T dm g; c x R^T dm g],  F_int = -[R f; R n]
// of which the task takes x and y. Without the wrist sensor the free arm's measured force is 0.
TEST(EveryScenario, TheWristSensorReadsTheUnbelievedToolOnThePlanarArm) {
  std::vector<yaml::Override> sets = {{"simulation.duration", "0.6"},       {"robot.gravity", "[0, -9.81]"},
                                      {"tool.mass", "2"},                   {"tool.com", "[0.05, 0.02, 0]"},
                                      {"controller_tool.mass", "1"},        {"sensor.wrist", "true"},
                                      {"sensor.offset", "[3, -2, 1, 0.2, 0.1, -0.3]"}};
  const RobotScenario s = planar_scenario(sets);
  ASSERT_TRUE(s.wrist_sensor);
  EXPECT_EQ(s.controller_tool.com_E, s.tool.com_E);  // controller_tool defaults to tool, item by item
  const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased);
  const auto plant = scenario_plant(s);
  // the true arm carries the tool: at rest its h is the bare arm's less J_c^T m g, J_c the
  // Jacobian of the tool's centre of mass c (in E): J_c = J_v - [R c]x J_w
  {
    RobotScenario bare = s;
    bare.tool = {};
    const auto arm = scenario_plant(bare);
    const JointVector q = start_configuration(s).q, rest = JointVector::Zero(2);
    RobotData with = plant->make_data(), without = arm->make_data();
    plant->compute(q, rest, with);
    arm->compute(q, rest, without);
    const Eigen::Vector3d rc = with.X_WE.linear() * s.tool.com_E;
    Eigen::Matrix3d skew;
    skew << 0, -rc.z(), rc.y(), rc.z(), 0, -rc.x(), -rc.y(), rc.x(), 0;
    const Eigen::MatrixXd j_c = Eigen::MatrixXd(with.J_WE.topRows<3>()) - skew * Eigen::MatrixXd(with.J_WE.bottomRows<3>());
    const Eigen::VectorXd want = Eigen::VectorXd(without.h) - j_c.transpose() * (s.tool.mass * plant->gravity_W());
    EXPECT_LT((Eigen::VectorXd(with.h) - want).norm(), 1e-9) << with.h.transpose() << "\n" << want.transpose();
  }
  RobotData now = plant->make_data(), start = plant->make_data();
  plant->compute_kinematics(start_configuration(s).q, start);
  const Eigen::Vector3d dmg = (s.tool.mass - s.controller_tool.mass) * plant->gravity_W();
  ASSERT_GT(dmg.norm(), 9.0);
  int free = 0;
  double largest = 0.0;
  for (const SimulationSample& x : r.samples) {
    if (x.force.norm() != 0.0) continue;  // in contact: the wall's force adds to it
    plant->compute_kinematics(x.q, now);
    const Eigen::Matrix3d& R = now.X_WE.linear();
    const Eigen::Matrix3d& R0 = start.X_WE.linear();
    const Eigen::Vector3d f = R.transpose() * dmg - R0.transpose() * dmg;
    const Eigen::Vector2d want = (-(R * f)).head<2>();
    ASSERT_LT((x.force_measured - want).norm(), 1e-9) << "t = " << x.t;
    largest = std::max(largest, want.norm());
    ++free;
  }
  EXPECT_GT(free, 100);
  EXPECT_GT(largest, 1e-2);  // the arm did turn: the test can see the weight

  sets.erase(sets.begin() + 5, sets.end());  // no wrist sensor: the free arm's force is zero
  const SimulationResult direct = run_robot_scenario(planar_scenario(sets), Method::kDynamicsBased);
  for (const SimulationSample& x : direct.samples) {
    if (x.force.norm() == 0.0) {
      ASSERT_EQ(x.force_measured.norm(), 0.0) << "t = " << x.t;
    }
  }
}

}  // namespace
}  // namespace impctl
