// The contact task for any arm (robot_scenario.hpp, configs/panda-wall*.yaml): the loader's
// errors, the three methods on the Panda in 6-D against closed forms (the springs in series;
// DB-IC's static error under a tool heavier than believed), and Eq. 19's inverse kinematics on
// the redundant arm (posture, joint ranges).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/sim/ideal_impedance.hpp"
#include "impctl/sim/wall_slide_trajectory.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "config_text.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

std::string read(const std::string& relative) { return test::source_text(relative); }

// the configs name models/ relative to the repository: load them from there
RobotScenario load(const std::string& config, const std::vector<yaml::Override>& overrides = {}) {
  const std::string text = test::config_text(config);
  const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(text, config).load(overrides);
  std::string all;
  for (const auto& e : r.errors) all += e.message() + "\n";
  EXPECT_TRUE(r.ok()) << all;
  return r.scenario;
}

yaml::Override set(const std::string& key, const std::string& value) { return {key, value}; }

TEST(RobotScenarioConfig, EveryProblemNamedAtOnce) {
  const std::string text = R"(
robot: {model: )" + std::string(IMPCTL_SOURCE_DIR) + R"(/models/panda.urdf, tip: panda_link8}
task: {axes: "x,y,z", slide_lenght: 0.1}
impedance: {mass: [1, 2], compliance_frame: [0, 0, 0.5]}
pb: {p_gain: [[1, 2], [3, 4]]}
null_space: {stiffness: [1, 2, 3]}
)";
  const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(text, "<test>").load();
  std::string all;
  for (const auto& e : r.errors) all += e.message() + "\n";
  for (const char* field : {"task.slide_lenght", "impedance.mass", "pb.p_gain", "null_space.stiffness", "start.q"}) {
    EXPECT_NE(all.find(std::string(field) + " = "), std::string::npos) << field << "\n" << all;
  }
  EXPECT_NE(all.find("did you mean task.slide_length?"), std::string::npos) << all;
  // sized by the arm: 7 joints, and by the task: 3 coordinates
  EXPECT_NE(all.find("list of 7"), std::string::npos) << all;
  EXPECT_NE(all.find("3 x 3 matrix"), std::string::npos) << all;
}

// start.x on an arm other than the paper's: the Panda's translation task started from a point, its
// configuration solved from start.q as the seed; the trajectory starts at start.x exactly; and a
// point reached only outside a joint's range is refused by start.x
TEST(RobotScenarioConfig, StartXIsSolvedFromStartQAndKeptWithinTheJointsRanges) {
  std::string text = read("configs/panda-wall.yaml");
  text.replace(text.find("model: models/"), 14, std::string("model: ") + IMPCTL_SOURCE_DIR + "/models/");
  const std::vector<yaml::Override> translation = {
      set("task.axes", "x,y,z"), set("impedance.mass", "5"), set("impedance.damping", "300"),
      set("impedance.stiffness", "2000"), set("start.x", "[0.30, 0.02, 0.50]")};
  const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(text, "panda-wall").load(translation);
  ASSERT_TRUE(r.ok()) << r.errors.front().message();
  const RobotScenario& s = r.scenario;
  RobotData d = s.robot_model->make_data();
  const IkResult start = start_configuration(s);  // from start.q, the file's ready pose, as the seed
  ASSERT_EQ(start.status, IkStatus::kOk);
  EXPECT_NE(start.q, s.q_start);
  s.robot_model->compute_kinematics(start.q, d);
  EXPECT_LT((d.X_WE.translation() - Eigen::Vector3d(0.30, 0.02, 0.50)).norm(), 1e-9);
  TaskVector x0, xd0;
  scenario_trajectory(s).sample(0.0, x0, xd0);
  EXPECT_EQ(x0, Eigen::Vector3d(0.30, 0.02, 0.50));
  // the two-link arm from its URDF with joint 2 limited to [-0.1, 0.1] rad: (0.45, 0) needs |q2| ~ 1.9
  std::string urdf = read("models/two_link.urdf");
  const std::string joint2 = "<joint name=\"joint2\" type=\"continuous\">";
  ASSERT_NE(urdf.find(joint2), std::string::npos);
  urdf.replace(urdf.find(joint2), joint2.size(),
               "<joint name=\"joint2\" type=\"revolute\"><limit lower=\"-0.1\" upper=\"0.1\" effort=\"100\" velocity=\"10\"/>");
  const std::string path = testing::TempDir() + "/two_link_narrow.urdf";
  std::ofstream(path) << urdf;
  const yaml::ScenarioLoadResult narrow =
      yaml::ScenarioSource::from_string(test::on_paper_nominal("robot: {model: " + path + ", tip: tip}\nstart: {elbow: null}\n"))
          .load({set("start.q", "[0, 0.05]")});
  ASSERT_FALSE(narrow.ok());
  EXPECT_EQ(narrow.errors.front().field, "start.x") << narrow.errors.front().message();
  EXPECT_NE(narrow.errors.front().message().find("outside its range [-0.1, 0.1]"), std::string::npos)
      << narrow.errors.front().message();
}

TEST(RobotScenarioConfig, TheStartMustBeOutsideTheWallAndInTheJointsRanges) {
  for (const auto& [key, value, field] :
       std::vector<std::tuple<std::string, std::string, std::string>>{{"wall.point", "[0.2, 0, 0]", "start.q"},
                                                                      {"start.q", "[0, -0.785, 0, -0.01, 0, 1.571, 0.785]",
                                                                       "start.q[4]"},
                                                                      {"task.slide_direction", "[1, 0, 0]",
                                                                       "task.slide_direction"}}) {
    std::string text = read("configs/panda-wall.yaml");
    text.replace(text.find("model: models/"), 14, std::string("model: ") + IMPCTL_SOURCE_DIR + "/models/");
    const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(text, "panda-wall").load({set(key, value)});
    ASSERT_FALSE(r.ok()) << key;
    EXPECT_EQ(r.errors.front().field, field) << r.errors.front().message();
  }
}

TEST(RobotScenarioConfig, WhatItWritesItReadsBack) {
  const RobotScenario s = load("configs/panda-wall-heavy-tool.yaml");
  const yaml::ScenarioLoadResult again = yaml::ScenarioSource::from_string(yaml::to_yaml(s), "<again>").load();
  ASSERT_TRUE(again.ok()) << again.errors.front().message();
  EXPECT_EQ(yaml::to_yaml(again.scenario), yaml::to_yaml(s));
  EXPECT_EQ(s.tool.mass, 2.0);
  EXPECT_EQ(s.controller_tool.mass, 1.0);
  EXPECT_EQ(s.controller_tool.com_E, s.tool.com_E);  // defaults to the true tool's
}

// the end of the first inside phase (t = 1.1 s, before x_0 leaves): the contact is steady and the
// force along the normal is the two springs in series, K_m K_e / (K_m + K_e) times x_0's depth
double force_at_end_of_contact(const SimulationResult& r) {
  for (const auto& s : r.samples) {
    if (s.t >= 1.099) return s.force(0);
  }
  return 0.0;
}

TEST(PandaWall, EachMethodPressesWithTheSpringsInSeriesAndHoldsTheOrientation) {
  const RobotScenario s = load("configs/panda-wall.yaml", {set("simulation.duration", "1.2")});
  const double k_m = s.impedance.stiffness(0, 0), k_e = s.wall.stiffness;
  const double series = k_m * k_e / (k_m + k_e) * s.task.depth;
  for (Method m : {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel}) {
    const SimulationResult r = run_robot_scenario(s, m);
    ASSERT_FALSE(r.metrics.diverged) << method_name(m);
    EXPECT_EQ(r.metrics.fault, "none") << method_name(m);
    EXPECT_NEAR(force_at_end_of_contact(r), series, 0.01 * series) << method_name(m);
    // the orientation held: the end effector's against x_0's (the start's), in rad
    double worst = 0.0;
    for (const auto& x : r.samples) worst = std::max(worst, s.axes.difference(x.x, x.x0).tail(3).norm());
    std::printf("[ measured ] %s: orientation from x_0's at most %.4f rad\n", std::string(method_name(m)).c_str(), worst);
    RobotScenario bare = s;
    bare.guard_enabled = false;
    const SimulationResult u = run_robot_scenario(bare, m);
    double worst_bare = 0.0;
    for (const auto& x : u.samples) worst_bare = std::max(worst_bare, s.axes.difference(x.x, x.x0).tail(3).norm());
    std::printf("[ measured ] %s unguarded: %.6f rad\n", std::string(method_name(m)).c_str(), worst_bare);
    // unguarded, only the sampled loop moves it (a milliradian); the guard's torque-rate limit
    // (1000 N m/s) clips the impact's torque steps and costs tens of milliradians
    EXPECT_LT(worst_bare, 5e-3) << method_name(m);
    EXPECT_LT(worst, 0.05) << method_name(m);
    EXPECT_GT(r.metrics.rate_limited_cycles, 0) << method_name(m);
    if (m != Method::kDynamicsBased) {
      EXPECT_EQ(r.metrics.ik_failed_cycles, 0) << method_name(m);
      EXPECT_LE(r.metrics.max_ik_iterations, 5) << method_name(m);
    }
  }
}

TEST(PandaWall, DbIcsErrorUnderAHeavierToolIsItsClosedForm) {
  // At rest with the tool heavier than believed, DB-IC's torque lacks the extra weight's
  // Delta g = h_plant(q, 0) - h_belief(q, 0). The plant at rest: Delta g = H_b J^# M^-1 K e + N^T
  // tau_ns, and J H_b^-1 N^T = 0 (the dynamically consistent projector), so the pose error is
  //   e = x_0 (-) x = K^-1 M J H_b^-1 Delta g.
  // Free of the wall and at rest: no slide, the second half of the first cycle (x_0 at the start).
  const RobotScenario s = load("configs/panda-wall-heavy-tool.yaml",
                               {set("task.slide_length", "0"), set("simulation.duration", "2.09")});
  const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased);
  ASSERT_FALSE(r.metrics.diverged);
  const SimulationSample& last = r.samples.back();
  ASSERT_LT(last.qdot.norm(), 1e-3);  // at rest
  const auto plant = scenario_plant(s), belief = scenario_belief(s);
  RobotData p = plant->make_data(), b = belief->make_data();
  const JointVector zero = JointVector::Zero(7);
  plant->compute(last.q, zero, p);
  belief->compute(last.q, zero, b);
  const TaskJacobian j = s.axes.select_rows(b.J_WE);
  const TaskVector predicted = s.impedance.stiffness.llt().solve(
      TaskVector(s.impedance.mass * (j * b.H.ldlt().solve(JointVector(p.h - b.h)))));
  const TaskVector measured = s.axes.difference(last.x0, last.x);
  EXPECT_GT(predicted.head(3).norm(), 2e-3);  // millimetres: the test can see it
  EXPECT_NEAR((measured - predicted).norm(), 0.0, 0.02 * predicted.norm()) << measured.transpose() << "\n"
                                                                            << predicted.transpose();
  // the nominal tool: no such error
  const RobotScenario nominal = load("configs/panda-wall.yaml", {set("task.slide_length", "0"),
                                                                 set("simulation.duration", "2.09")});
  const SimulationResult nominal_run = run_robot_scenario(nominal, Method::kDynamicsBased);
  const SimulationSample& rest = nominal_run.samples.back();
  EXPECT_LT(s.axes.difference(rest.x0, rest.x).norm(), 0.05 * predicted.norm());
}

// task.approach_time: x_0 steps along the wall's normal at 0 (the planar task's Fig. 4) and ramps
// at d_in / approach_time over the first approach_time of each half otherwise, in and out; the
// slide along s is the same in both; the ramp's velocity is its position's derivative
TEST(WallSlideTask, TheApproachIsAStepAtZeroAndARampOtherwise) {
  Eigen::Isometry3d X_start = Eigen::Isometry3d::Identity();
  X_start.translation() = Eigen::Vector3d(0.3, 0.0, 0.5);
  WallParams wall;
  wall.point = Eigen::Vector3d(0.4, 0.0, 0.0);
  WallSlideTaskParams task;  // d_in = 0.1 + 0.01 = 0.11 m, L = 0.1 m over 1 s halves from 0.1 s
  task.approach_time = 0.0;
  const WallSlideTrajectory step(TaskAxes::translation(), X_start, wall, task);
  task.approach_time = 0.2;
  const WallSlideTrajectory ramp(TaskAxes::translation(), X_start, wall, task);
  ASSERT_NEAR(ramp.inside_distance(), 0.11, 1e-15);
  TaskVector x(3), v(3), xs(3), vs(3);
  const auto at = [&](const WallSlideTrajectory& t, double time, TaskVector& p, TaskVector& d) { t.sample(time, p, d); };
  // a quarter into the ramp in: a quarter of d_in at 0.55 m/s; the step is all the way in at rest
  at(ramp, 0.15, x, v);
  at(step, 0.15, xs, vs);
  EXPECT_NEAR(x(0), 0.3 + 0.25 * 0.11, 1e-12);
  EXPECT_NEAR(v(0), 0.55, 1e-12);
  EXPECT_NEAR(xs(0), 0.3 + 0.11, 1e-12);
  EXPECT_EQ(vs(0), 0.0);
  EXPECT_NEAR(x(1), 0.1 * 0.05, 1e-12);  // the slide: L / (period / 2) = 0.1 m/s, in both
  EXPECT_NEAR(xs(1), x(1), 1e-15);
  EXPECT_NEAR(v(1), 0.1, 1e-12);
  // past the ramp the two agree; half-way through the ramp out, half of d_in at -0.55 m/s
  at(ramp, 0.5, x, v);
  at(step, 0.5, xs, vs);
  EXPECT_NEAR(x(0), xs(0), 1e-15);
  EXPECT_EQ(v(0), 0.0);
  at(ramp, 1.2, x, v);
  at(step, 1.2, xs, vs);
  EXPECT_NEAR(x(0), 0.3 + 0.5 * 0.11, 1e-12);
  EXPECT_NEAR(v(0), -0.55, 1e-12);
  EXPECT_NEAR(xs(0), 0.3, 1e-12);
  EXPECT_NEAR(x(2), 0.5, 1e-15);  // off the plane of n and s nothing moves
  // velocity = d position / dt inside the ramps (central differences)
  for (double t : {0.13, 0.27, 1.15, 1.29}) {
    TaskVector a(3), b(3), d(3);
    at(ramp, t - 1e-6, a, d);
    at(ramp, t + 1e-6, b, d);
    at(ramp, t, x, v);
    EXPECT_NEAR((b(0) - a(0)) / 2e-6, v(0), 1e-6) << t;
  }
}

// configs/panda-wall.yaml's comments state its geometry; they are checked against the arm's
// forward kinematics and the trajectory, and its phases against their definition
// (run_metrics.hpp): x_0 crosses the wall 3.1/4.1 of the way through the 0.2 s ramp in, holds its
// depth from the ramp's end (0.3 s) to the start of the ramp out (1.1 s), and leaves the wall
// 1/4.1 of the way through it
TEST(PandaWall, TheConfigsCommentsAreItsGeometryAndItsHoldsAreBetweenTheRamps) {
  const RobotScenario s = load("configs/panda-wall.yaml");
  const auto arm = scenario_plant(s);
  RobotData d = arm->make_data();
  arm->compute_kinematics(s.q_start, d);
  const double flange_x = d.X_WE.translation().x(), gap = s.wall.point.x() - flange_x;
  const WallSlideTrajectory x0 = scenario_trajectory(s);
  const std::string text = read("configs/panda-wall.yaml");
  char said[128];
  std::snprintf(said, sizeof(said), "p_WE x = %.4f m", flange_x);
  EXPECT_NE(text.find(said), std::string::npos) << said;
  std::snprintf(said, sizeof(said), "%.1f cm in front of the start", 100.0 * gap);
  EXPECT_NE(text.find(said), std::string::npos) << said;
  std::snprintf(said, sizeof(said), "ramps %.1f cm in and out (%.1f cm to the wall", 100.0 * x0.inside_distance(),
                100.0 * gap);
  EXPECT_NE(text.find(said), std::string::npos) << said;
  EXPECT_NEAR(x0.inside_distance(), gap + s.task.depth, 1e-15);
  // the phases, from x_0 alone
  const Wall wall(s.wall);
  const IdealImpedance reference(s.axes, wall, s.impedance, x0, s.simulation.plant_step);
  const double dt = s.simulation.control_period;
  const long samples = std::lround(s.simulation.duration / dt) + 1;
  const auto phases = reference.inside_phases(d.X_WE.translation(), dt, samples);
  ASSERT_EQ(phases.size(), 2u);
  const double ramp = s.task.approach_time, d_in = x0.inside_distance();
  for (std::size_t c = 0; c < 2; ++c) {
    const double cycle = s.task.start_time + s.task.period * static_cast<double>(c);
    const double half = cycle + 0.5 * s.task.period;
    EXPECT_EQ(phases[c].begin, static_cast<long>(std::ceil((cycle + ramp * gap / d_in) / dt + 1e-9))) << c;
    EXPECT_EQ(phases[c].hold_begin, std::lround((cycle + ramp) / dt)) << c;
    EXPECT_EQ(phases[c].hold_end, std::lround(half / dt) + 1) << c;  // x_0 is still at full depth at t = half
    EXPECT_EQ(phases[c].end, static_cast<long>(std::ceil((half + ramp * s.task.depth / d_in) / dt - 1e-9))) << c;
  }
}

TEST(PandaWall, KdlAndMujocoGiveTheSameRun) {
  // the same arm from its URDF (KDL) and its MJCF (MuJoCo): two implementations of every term
  const RobotScenario urdf = load("configs/panda-wall.yaml", {set("simulation.duration", "0.6")});
  const RobotScenario mjcf =
      load("configs/panda-wall.yaml", {set("simulation.duration", "0.6"),
                                       set("robot.model", std::string(IMPCTL_SOURCE_DIR) + "/models/panda.xml"),
                                       set("robot.tip", ""), set("robot.site", "panda_link8")});
  for (Method m : {Method::kDynamicsBased, Method::kInstantaneousModel}) {
    const SimulationResult a = run_robot_scenario(urdf, m), b = run_robot_scenario(mjcf, m);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      worst = std::max(worst, urdf.axes.difference(a.samples[k].x, b.samples[k].x).norm());
    }
    EXPECT_LT(worst, 1e-8) << method_name(m);  // [m, rad]: the models agree to ~1e-12 term by term
    EXPECT_GT(a.metrics.peak_force, 10.0) << method_name(m);  // through the impact
  }
}

TEST(PandaWall, TheWristSensorIsTaredAndReadsTheUnbelievedWeight) {
  // At rest and free (no slide, the end of the first cycle), the sensor at E tared at the start.
  // The tool as believed, with an offset: the compensated reading is zero. The tool twice as heavy:
  // taring took the extra weight at the start pose for offset, so what remains is its change since,
  // by hand in S = E:  env = dG(now) - dG(start),  dG = [R^T dm g; c x R^T dm g],  F_int = -[R f; R n]
  const std::vector<yaml::Override> rest = {set("task.slide_length", "0"), set("simulation.duration", "2.09"),
                                            set("sensor.wrist", "true"),
                                            set("sensor.offset", "[3, -2, 1, 0.2, 0.1, -0.3]")};
  const SimulationResult nominal = run_robot_scenario(load("configs/panda-wall.yaml", rest), Method::kPositionBased);
  EXPECT_NEAR(nominal.samples.back().force_measured.norm(), 0.0, 1e-9);
  const RobotScenario heavy = load("configs/panda-wall-heavy-tool.yaml", rest);
  const SimulationResult r = run_robot_scenario(heavy, Method::kPositionBased);
  const SimulationSample& last = r.samples.back();
  const auto plant = scenario_plant(heavy);
  RobotData now = plant->make_data(), start = plant->make_data();
  plant->compute_kinematics(last.q, now);
  plant->compute_kinematics(heavy.q_start, start);
  const Eigen::Vector3d dmg = (heavy.tool.mass - heavy.controller_tool.mass) * plant->gravity_W();
  const Eigen::Vector3d& c = heavy.tool.com_E;
  const Eigen::Matrix3d& R = now.X_WE.linear();
  const Eigen::Matrix3d& R0 = start.X_WE.linear();
  const Eigen::Vector3d f = R.transpose() * dmg - R0.transpose() * dmg;
  const Eigen::Vector3d n = c.cross(R.transpose() * dmg) - c.cross(R0.transpose() * dmg);
  TaskVector want(6);
  want << -(R * f), -(R * n);
  EXPECT_NEAR((last.force_measured - want).norm(), 0.0, 1e-9) << last.force_measured.transpose() << "\n"
                                                                << want.transpose();
  EXPECT_GT(want.norm(), 1e-3);  // the wrist did turn under the extra weight: the test can see it
  // and the contact, pressed: the sensor reads the wall's force through the tool
  const SimulationResult pressing = run_robot_scenario(
      load("configs/panda-wall.yaml", {set("simulation.duration", "1.1"), set("sensor.wrist", "true")}),
      Method::kDynamicsBased);
  EXPECT_NEAR((pressing.samples.back().force_measured - pressing.samples.back().force).norm(), 0.0, 1e-9);
}

// ---------------------------------------------------------------- Eq. 19's IK on the Panda

struct PandaIk {
  RobotScenario s = load("configs/panda-wall.yaml");
  std::shared_ptr<const RobotModel> arm = scenario_belief(s);
  RobotData d = arm->make_data();
  TaskVector target() {
    arm->compute_kinematics(s.q_start, d);
    return s.axes.coordinates(d.X_WE);
  }
};

TEST(PandaIk, ThePostureStepMovesTheElbowWithoutMovingTheTask) {
  PandaIk p;
  const TaskVector x = p.target();
  DlsSettings settings;
  settings.posture = p.s.q_start;
  settings.posture(2) += 0.5;  // a posture along the self-motion: joint 3 turned
  settings.posture_gain = 0.2;
  JointVector q = p.s.q_start, q_plain = p.s.q_start;
  for (int call = 0; call < 30; ++call) {
    const IkResult with = inverse_kinematics_dls(*p.arm, p.s.axes, x, q, settings, p.d);
    ASSERT_EQ(with.status, IkStatus::kOk) << call;
    q = with.q;
    const IkResult without = inverse_kinematics_dls(*p.arm, p.s.axes, x, q_plain, DlsSettings{}, p.d);
    q_plain = without.q;
  }
  // the posture step alone (no iterations) moves the task at second order only: halving the
  // gain quarters the error it leaves
  DlsSettings only = settings;
  only.max_iterations = 0;
  const double big = inverse_kinematics_dls(*p.arm, p.s.axes, x, p.s.q_start, only, p.d).residual;
  only.posture_gain *= 0.5;
  const double small = inverse_kinematics_dls(*p.arm, p.s.axes, x, p.s.q_start, only, p.d).residual;
  EXPECT_GT(small, 0.0);
  EXPECT_NEAR(big / small, 4.0, 0.4);
  // the minimum-norm step stays where it was; the posture step moves towards q_ns
  EXPECT_NEAR((q_plain - p.s.q_start).norm(), 0.0, 1e-9);
  EXPECT_GT(q(2) - p.s.q_start(2), 0.1);
  // and the task is where it was asked
  p.arm->compute_kinematics(q, p.d);
  EXPECT_NEAR(p.s.axes.difference(x, p.s.axes.coordinates(p.d.X_WE)).norm(), 0.0, 1e-9);
}

TEST(PandaIk, AJointAtItsRangeIsLockedAndTheStatusSaysSo) {
  // a target 1.2 m in front: beyond the reach; the elbow (joint 4, range up to -0.0698 rad)
  // straightens against its stop and stays within it
  PandaIk p;
  TaskVector x = p.target();
  x(0) = 1.2;
  DlsSettings settings;
  settings.lower.resize(7);
  settings.upper.resize(7);
  for (int i = 0; i < 7; ++i) {
    settings.lower(i) = p.arm->joints()[static_cast<std::size_t>(i)].position_min;
    settings.upper(i) = p.arm->joints()[static_cast<std::size_t>(i)].position_max;
  }
  const IkResult r = inverse_kinematics_dls(*p.arm, p.s.axes, x, p.s.q_start, settings, p.d);
  EXPECT_EQ(r.status, IkStatus::kJointLimit);
  EXPECT_GE(r.locked_joints, 1);
  EXPECT_TRUE((r.q.array() >= settings.lower.array()).all() && (r.q.array() <= settings.upper.array()).all())
      << r.q.transpose();
  // without the ranges the iteration takes the elbow beyond its stop
  const IkResult free = inverse_kinematics_dls(*p.arm, p.s.axes, x, p.s.q_start, DlsSettings{}, p.d);
  EXPECT_FALSE((free.q.array() >= settings.lower.array()).all() && (free.q.array() <= settings.upper.array()).all());
}

}  // namespace
}  // namespace impctl
