// The plants (impctl/sim/plant.hpp): MuJoCo's wall has the stiffness it states (a static press),
// its wrist sensor's sign and frame (a static load), and the built-in and MuJoCo plants give the
// same metrics on the paper's planar task and on the Panda's wall task. Streaming runs equal
// kept ones bit for bit; the wall's Coulomb friction in the loop, on both plants.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impctl/mujoco/mujoco_plant.hpp"
#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/wall_slide_trajectory.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace impctl {
namespace {

const std::string kSource = IMPCTL_SOURCE_DIR;

RobotScenario planar(const std::vector<yaml::Override>& o = {}) {
  const auto r = yaml::ScenarioSource::from_file(kSource + "/configs/paper-2d-nominal.yaml").load(o);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front().message();
  return r.scenario;
}

RobotScenario robot(const std::string& config, std::vector<yaml::Override> more = {}) {
  // the configs name their files relative to the repository
  std::vector<yaml::Override> o = {{"robot.model", kSource + "/models/panda.urdf"},
                                   {"robot.mjcf", kSource + "/models/panda.xml"}};
  o.insert(o.end(), more.begin(), more.end());
  const auto r = yaml::ScenarioSource::from_file(kSource + "/configs/" + config).load(o);
  EXPECT_TRUE(r.errors.empty()) << r.errors.front().message();
  return r.scenario;
}

std::unique_ptr<Plant> mujoco_plant(const RobotScenario& s) {
  ParamErrors errors;
  std::unique_ptr<Plant> plant = mujoco::make_mujoco_plant(s, errors);
  EXPECT_TRUE(errors.empty()) << errors.front().message();
  return plant;
}

// The planar arm presses the wall with a force F along its normal (tau = J^T F, a PD along the
// wall and joint damping to settle): at rest the contact force is F and the penetration of E's
// origin beyond the wall's plane is F / K_e, within 2 % (the plate's spring, the contact's own
// compliance in series, measured 1e-7 m at 150 N), both as means over the last second.
TEST(MujocoPlant, AStaticPressGivesTheWallsStiffness) {
  // The Panda's wall and the paper's, and a damped wall (B_e acts explicitly: with MuJoCo's implicit
  // joint damping the contact kept a bias, 6 % of K_e at B_e = 2000; docs/plants.md).
  for (const auto& [stiffness, damping] : std::vector<std::pair<double, double>>{{2e4, 0}, {1e5, 0}, {2e5, 0}, {1e5, 2000}}) {
    RobotScenario s = planar({{"wall.stiffness", std::to_string(stiffness)}, {"wall.damping", std::to_string(damping)}});
    const std::unique_ptr<Plant> plant = mujoco_plant(s);
    const PlanarTwoLinkModel arm(test::true_arm(s));
    RobotData terms = arm.make_data();
    const auto data = plant->make_data();
    PlantState state(2);
    const JointVector q0 = start_configuration(s).q;
    plant->reset(q0, JointVector::Zero(2), *data);
    plant->sense(*data, state);
    const double y0 = state.X_WE.translation().y(), push = 150.0;  // [N] along +x, into the wall
    // means over the last second (the arm is at rest by then: checked below)
    double force = 0.0, penetration = 0.0, plate = 0.0;
    const int steps = 40000, averaged = 10000;  // 4 s, the last 1 s
    for (int k = 0; k < steps; ++k) {
      plant->sense(*data, state);
      arm.compute(state.q, state.qdot, terms);
      const Eigen::Vector3d p = state.X_WE.translation(), v = state.V_WE.head<3>();
      if (k >= steps - averaged) {
        force += state.contact_W(0) / averaged;
        penetration += (p.x() - s.wall.point.x()) / averaged;
        plate += static_cast<const mujoco::MujocoPlant&>(*plant).plate_displacement(*data) / averaged;
      }
      SpatialVector F = SpatialVector::Zero();
      F(0) = push;
      F(1) = 5e3 * (y0 - p.y()) - 200.0 * v.y();
      const JointVector tau = terms.J_WE.transpose() * F - 100.0 * state.qdot;
      plant->advance(tau, SpatialVector::Zero(), *data);
    }
    plant->sense(*data, state);
    EXPECT_LT(state.qdot.norm(), 1e-6) << "K_e = " << stiffness << ": not at rest";
    EXPECT_NEAR(force, push, 0.01 * push) << "K_e = " << stiffness;  // on average the push is the contact's
    EXPECT_NEAR(force / penetration, stiffness, 0.02 * stiffness) << "K_e = " << stiffness;
    // the compliance is the plate's spring: the contact itself is hard
    EXPECT_NEAR(plate, push / stiffness, 0.02 * push / stiffness);
    EXPECT_TRUE(state.in_contact);
  }
}

// The Panda held at rest at its ready pose (tau = h + J^T F_ext) with a 1 kg tool whose centre
// of mass is 5 cm out along E's z: the wrist load is the tool's weight and the external push,
// m g - F_ext, with the moment c x (m g) - (0 x F_ext) about E; through the simulation's
// conversion and the tool's compensation F_int is F_ext.
TEST(MujocoPlant, TheWristSensorsSignUnderAStaticLoad) {
  const RobotScenario s = robot("panda-wall.yaml");
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  const auto data = plant->make_data();
  PlantState state(7);
  RobotData terms = s.robot_model->make_data();
  const SpatialVector F_ext = (SpatialVector() << 4.0, -3.0, 2.0, 0.0, 0.0, 0.0).finished();
  plant->reset(s.q_start, JointVector::Zero(7), *data);
  for (int k = 0; k < 3; ++k) {
    plant->sense(*data, state);
    // the arm with its tool holds still: tau = h + J^T F_ext (h of the arm and the tool)
    const JointVector tau = state.bias + [&] {
      s.robot_model->compute(state.q, state.qdot, terms);
      return JointVector(terms.J_WE.transpose() * F_ext);
    }();
    plant->advance(tau, F_ext, *data);
  }
  plant->sense(*data, state);
  EXPECT_LT(state.qdot.norm(), 1e-9);
  const Eigen::Vector3d g = plant->gravity_W();
  const Eigen::Vector3d weight = s.tool.mass * g;
  const Eigen::Vector3d c_W = state.X_WE.linear() * s.tool.com_E;
  EXPECT_TRUE(state.has_wrist_load);
  EXPECT_NEAR((state.wrist_load_W.head<3>() - (weight - F_ext.head<3>())).norm(), 0.0, 1e-6)
      << state.wrist_load_W.transpose();
  EXPECT_NEAR((state.wrist_load_W.tail<3>() - c_W.cross(weight)).norm(), 0.0, 1e-6) << state.wrist_load_W.transpose();
  // F_int as the controllers would get it from a sensor at E compensating the tool
  ForceTorqueSensorParams mount;
  mount.tool_mass = s.tool.mass;
  mount.tool_com_S = s.tool.com_E;
  const ForceTorqueSensor sensor(mount);
  const SpatialVector reading = ForceTorqueSensor::reading_S(ForceTorqueSensorParams{}, 0.0, Eigen::Vector3d::Zero(),
                                                             SpatialVector(-state.wrist_load_W), state.X_WE, g,
                                                             SpatialVector::Zero());
  EXPECT_NEAR((sensor.contact_wrench_W(reading, state.X_WE, g) - F_ext).norm(), 0.0, 1e-6);
}

// robot.mjcf_site (never set by a shipped config: the Panda's MJCF names its flange site as the
// URDF names its tip) is the site the MuJoCo plant puts E at: a site the MJCF does not have is
// refused by its name, and naming the flange's gives the plant of the default
TEST(MujocoPlant, RobotMjcfSiteIsTheSiteOfE) {
  const RobotScenario named = robot("panda-wall.yaml", {{"robot.mjcf_site", "panda_link8"}});
  ParamErrors errors;
  EXPECT_NE(mujoco::make_mujoco_plant(named, errors), nullptr);
  EXPECT_TRUE(errors.empty());
  const RobotScenario wrong = robot("panda-wall.yaml", {{"robot.mjcf_site", "no_such_site"}});
  EXPECT_EQ(mujoco::make_mujoco_plant(wrong, errors), nullptr);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.front().message().find("'no_such_site'"), std::string::npos) << errors.front().message();
  EXPECT_EQ(errors.front().field, "robot.mjcf_site");  // the key the user gave, not the plant's own name for it
}

// The same task on both plants. Tolerances: contact losses equal; steady force within 1 %; peak
// force within 3 % (the impact: the plate's 2 g and the contact read one plant step late); RMS
// impedance error within 10 % of the built-in's (MuJoCo's split step is first-order Euler: at
// h = 1e-4 s the planar DB-IC's 0.107 mm is 0.114 mm, at 2e-5 s 0.108 mm: docs/plants.md).
void expect_same_metrics(const RunMetrics& builtin, const RunMetrics& mujoco, const std::string& what) {
  EXPECT_EQ(mujoco.contact_losses, builtin.contact_losses) << what;
  EXPECT_EQ(mujoco.status, "ok") << what;
  EXPECT_NEAR(mujoco.steady_force, builtin.steady_force, 0.01 * builtin.steady_force) << what;
  EXPECT_NEAR(mujoco.peak_force, builtin.peak_force, 0.03 * builtin.peak_force) << what;
  EXPECT_NEAR(mujoco.rms_impedance_error, builtin.rms_impedance_error, 0.10 * builtin.rms_impedance_error) << what;
  EXPECT_NEAR(mujoco.rms_orientation_error, builtin.rms_orientation_error, 0.10 * builtin.rms_orientation_error + 1e-12)
      << what;
}

TEST(PlantCrossCheck, ThePapersPlanarTaskOnBothPlants) {
  for (const char* stiffness : {"1e5", "2e5"}) {
    const RobotScenario s = planar({{"wall.stiffness", stiffness}});
    const std::unique_ptr<Plant> plant = mujoco_plant(s);
    RunOptions stream;
    stream.keep_samples = false;
    for (Method m : kAllMethods) {
      expect_same_metrics(run_robot_scenario(s, m, stream).metrics, run_robot_scenario(s, m, stream, plant.get()).metrics,
                          std::string(method_name(m)) + " K_e " + stiffness);
    }
  }
}

// A damped wall (B_e = 1000 N s/m, not in the shipped scenarios): DB-IC on both plants, within the
// same tolerances; without MuJoCo's wall damping its peak force would be 10 % high. (PB-IC's and
// IM-IC's impact peaks differ up to 8 % with a damped wall: the damping's jump at the impact is
// felt one plant step later; docs/plants.md.)
TEST(PlantCrossCheck, ADampedWallOnBothPlants) {
  const RobotScenario s = planar({{"wall.damping", "1000"}});
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  RunOptions stream;
  stream.keep_samples = false;
  expect_same_metrics(run_robot_scenario(s, Method::kDynamicsBased, stream).metrics,
                      run_robot_scenario(s, Method::kDynamicsBased, stream, plant.get()).metrics, "DB-IC, B_e 1000");
}

// wall.friction_speed, the regularisation v_s (1e-3 m/s by default, never set by a shipped config):
// at v_s = 0.5 m/s the tip's 0.2 m/s slide is inside the viscous region, and the tangential force
// is mu F_n v_t / sqrt(v_t^2 + v_s^2), about 0.37 mu F_n, sample by sample
TEST(BuiltinPlant, TheFrictionsRegularisationSpeedIsWallFrictionSpeed) {
  const RobotScenario s = planar({{"wall.friction", "0.3"}, {"wall.friction_speed", "0.5"}});
  const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased);
  int viscous = 0;
  for (const auto& x : r.samples) {
    if (!x.in_contact || std::abs(x.xdot(1)) < 1e-2) continue;
    EXPECT_NEAR(x.force(1), 0.3 * x.force(0) * x.xdot(1) / std::hypot(x.xdot(1), 0.5), 1e-9 * x.force(0)) << x.t;
    if (std::abs(x.force(1)) < 0.5 * 0.3 * x.force(0)) ++viscous;
  }
  EXPECT_GT(viscous, 1000);
}

// A wall with friction (mu = 0.3, not in the shipped scenarios): the three methods slide along it
// at about 0.2 m/s on both plants, within the same tolerances (the MuJoCo plant applies the wall's
// friction law at E, its header says why; MuJoCo's own frictional contact chattered).
TEST(PlantCrossCheck, AWallWithFrictionOnBothPlants) {
  const RobotScenario s = planar({{"wall.friction", "0.3"}});
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  RunOptions stream;
  stream.keep_samples = false;
  for (Method m : kAllMethods) {
    const RunMetrics builtin = run_robot_scenario(s, m, stream).metrics;
    expect_same_metrics(builtin, run_robot_scenario(s, m, stream, plant.get()).metrics,
                        std::string(method_name(m)) + ", mu 0.3");
    // the friction is felt: the steady force is 4 % above the frictionless run's (the arm's
    // reaction to the drag along the wall), well outside the tolerance of 1 %
    EXPECT_GT(builtin.steady_force, 1.03 * run_robot_scenario(planar(), m, stream).metrics.steady_force) << method_name(m);
  }
}

// Coulomb friction on the MuJoCo plant, as on the built-in (BuiltinPlant.CoulombFrictionAlongTheWall
// InTheLoop): while DB-IC slides along the wall the tangential force the plant reports is mu times
// its normal force and points along the motion. The friction is computed from the push of one
// plant step before (h = 1e-4 s; the sample's normal force is this step's): within 1 % plus
// mu |dF_n/dt| h, the normal force's rise over that step (2.8 N at the impacts, 26 N/ms).
TEST(MujocoPlant, CoulombFrictionAlongTheWallInTheLoop) {
  const RobotScenario s = planar({{"wall.friction", "0.3"}});
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased, RunOptions{}, plant.get());
  const double h = plant->step();
  int sliding = 0;
  for (std::size_t k = 1; k + 1 < r.samples.size(); ++k) {
    const auto& x = r.samples[k];
    // inside a contact phase (at its first and last samples the force jumps from or to zero
    // within the sample interval, which the samples' rate does not bound)
    if (!x.in_contact || !r.samples[k - 1].in_contact || !r.samples[k + 1].in_contact) continue;
    if (std::abs(x.xdot(1)) < 1e-2 || x.force(0) < 10.0) continue;
    ++sliding;
    const double rate = (r.samples[k + 1].force(0) - r.samples[k - 1].force(0)) /
                        (r.samples[k + 1].t - r.samples[k - 1].t);  // dF_n/dt [N/s]
    EXPECT_GT(x.force(1) * x.xdot(1), 0.0) << x.t;
    EXPECT_NEAR(std::abs(x.force(1)), 0.3 * x.force(0), 0.01 * 0.3 * x.force(0) + 0.3 * std::abs(rate) * h) << x.t;
  }
  EXPECT_GT(sliding, 1000);
}

#ifndef IMPCTL_SANITIZED_BUILD  // the Panda in the release build only (18 s there, minutes under ASan)
void panda_cross_check(const std::string& config) {
  const RobotScenario s = robot(config);
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  RunOptions stream;
  stream.keep_samples = false;
  for (Method m : kAllMethods) {
    expect_same_metrics(run_robot_scenario(s, m, stream).metrics, run_robot_scenario(s, m, stream, plant.get()).metrics,
                        config + " " + std::string(method_name(m)));
  }
}

TEST(PlantCrossCheck, ThePandaWallTaskOnBothPlants) { panda_cross_check("panda-wall.yaml"); }
TEST(PlantCrossCheck, ThePandaWallVariantsOnBothPlants) {
  panda_cross_check("panda-wall-heavy-tool.yaml");
  panda_cross_check("panda-wall-stiff.yaml");
}
// friction in 6-D: the Panda's tool drags along the wall (DB-IC; the other methods' IK makes
// the three runs 18 s)
TEST(PlantCrossCheck, ThePandaWallWithFrictionOnBothPlants) {
  RobotScenario s = robot("panda-wall.yaml");
  s.wall.friction = 0.3;
  const std::unique_ptr<Plant> plant = mujoco_plant(s);
  RunOptions stream;
  stream.keep_samples = false;
  expect_same_metrics(run_robot_scenario(s, Method::kDynamicsBased, stream).metrics,
                      run_robot_scenario(s, Method::kDynamicsBased, stream, plant.get()).metrics, "Panda DB-IC, mu 0.3");
}

// The Panda's task ramps x_0 in and out (task.approach_time). Its holds, from the config's own
// numbers: x_0 at full depth from start_time + approach_time to start_time + period / 2 of each
// cycle, the ramp out for approach_time after. The contact's transitions counted here by time,
// from the kept samples, apart from the metrics' own count by the phases' sample indices.
struct ContactTransitions {
  int in_holds = 0, on_ramps_out = 0;
  double first_in_hold_after_hold_start = -1.0;  // [s] into its hold
};
ContactTransitions transitions(const RobotScenario& s, const SimulationResult& r) {
  ContactTransitions c;
  const WallSlideTaskParams& t = s.task;
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    if (!(r.samples[k - 1].in_contact && !r.samples[k].in_contact)) continue;
    const double into = std::fmod(r.samples[k].t - t.start_time, t.period);  // time into the cycle
    if (into >= t.approach_time - 1e-9 && into < 0.5 * t.period - 1e-9) {
      if (c.in_holds++ == 0) c.first_in_hold_after_hold_start = into - t.approach_time;
    } else if (into >= 0.5 * t.period - 1e-9 && into < 0.5 * t.period + t.approach_time - 1e-9) {
      ++c.on_ramps_out;
    }
  }
  return c;
}

TEST(PandaWallMetrics, ADepartureOnTheRampOutIsNoLossAndTheHoldPressesWithTheSpringsInSeries) {
  RobotScenario s = robot("panda-wall.yaml");
  s.guard_enabled = false;  // the method alone
  const double k_m = s.impedance.stiffness(0, 0), k_e = s.wall.stiffness;
  const double series = k_m * k_e / (k_m + k_e) * s.task.depth;  // 18.18 N
  const std::unique_ptr<Plant> mujoco = mujoco_plant(s);
  for (const Plant* plant : {static_cast<const Plant*>(nullptr), static_cast<const Plant*>(mujoco.get())}) {
    const std::string what = plant == nullptr ? "builtin" : "mujoco";
    const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased, {}, plant);
    ASSERT_EQ(r.metrics.status, "ok") << what;
    const ContactTransitions c = transitions(s, r);
    EXPECT_EQ(c.on_ramps_out, 2) << what;  // the robot does leave before x_0 crosses the wall: twice
    EXPECT_EQ(c.in_holds, 0) << what;
    EXPECT_EQ(r.metrics.contact_losses, 0) << what;
    EXPECT_EQ(r.metrics.ideal_contact_losses, 0) << what;
    EXPECT_DOUBLE_EQ(r.metrics.time_out_of_contact, 0.0) << what;
    EXPECT_NEAR(r.metrics.steady_force, series, 0.01 * series) << what;
    EXPECT_NEAR(r.metrics.ideal_steady_force, series, 0.01 * series) << what;
    std::printf("[ measured ] %s: steady force %.4f N, the springs in series %.4f N\n", what.c_str(),
                r.metrics.steady_force, series);
  }
}

TEST(PandaWallMetrics, ImpactReboundsInTheHoldAreLosses) {
  // the tool twice as heavy as believed (unguarded) and the guard's torque-rate limit (nominal
  // tool) each make the robot rebound off the wall once per cycle, early in the hold; the ideal
  // model does not
  RobotScenario heavy = robot("panda-wall-heavy-tool.yaml");
  heavy.guard_enabled = false;
  RobotScenario guarded = robot("panda-wall.yaml");
  for (const RobotScenario* s : {&heavy, &guarded}) {
    const std::string what = s == &heavy ? "heavy tool" : "guarded";
    const SimulationResult r = run_robot_scenario(*s, Method::kDynamicsBased);
    ASSERT_EQ(r.metrics.status, "ok") << what;
    const ContactTransitions c = transitions(*s, r);
    EXPECT_EQ(r.metrics.contact_losses, 2) << what;
    EXPECT_EQ(c.in_holds, r.metrics.contact_losses) << what;
    EXPECT_EQ(r.metrics.max_phase_contact_losses, 1) << what;
    EXPECT_GE(c.first_in_hold_after_hold_start, 0.0) << what;
    EXPECT_LT(c.first_in_hold_after_hold_start, 0.1) << what;  // the impact's rebound
    EXPECT_GT(r.metrics.time_out_of_contact, 0.0) << what;
    EXPECT_EQ(r.metrics.ideal_contact_losses, 0) << what;
  }
}
#endif

// A run that streams its samples has the metrics of one that keeps them, bit for bit; an
// observer sees every sample; a stop ends the run where it is.
TEST(StreamingRun, MetricsEqualTheKeptSamplesBitForBit) {
  const RobotScenario s = planar();
  struct Count final : SampleObserver {
    long n = 0;
    double last_t = -1.0;
    std::atomic<bool>* stop = nullptr;
    void on_sample(const SimulationSample& x) override {
      ++n;
      last_t = x.t;
      if (stop != nullptr && n == 1000) stop->store(true);
    }
  };
  for (Method m : kAllMethods) {
    const SimulationResult kept = run_robot_scenario(s, m);
    Count count;
    RunOptions stream;
    stream.keep_samples = false;
    stream.observer = &count;
    const SimulationResult streamed = run_robot_scenario(s, m, stream);
    EXPECT_TRUE(streamed.samples.empty());
    EXPECT_EQ(count.n, static_cast<long>(kept.samples.size()));
    EXPECT_EQ(streamed.sample_count, count.n);
    const RunMetrics& a = kept.metrics;
    const RunMetrics& b = streamed.metrics;
    EXPECT_EQ(a.rms_impedance_error, b.rms_impedance_error);
    EXPECT_EQ(a.peak_force, b.peak_force);
    EXPECT_EQ(a.steady_force, b.steady_force);
    EXPECT_EQ(a.ideal_steady_force, b.ideal_steady_force);
    EXPECT_EQ(a.peak_torque_rate, b.peak_torque_rate);
    EXPECT_EQ(a.time_out_of_contact, b.time_out_of_contact);
    // the stored samples' own metrics (run_metrics) are the run's
    EXPECT_EQ(run_metrics(kept.samples, s.simulation.control_period).steady_force, a.steady_force);
    // a stop after 1000 samples
    std::atomic<bool> stop{false};
    Count stopping;
    stopping.stop = &stop;
    RunOptions stoppable = stream;
    stoppable.observer = &stopping;
    stoppable.stop = &stop;
    const SimulationResult stopped = run_robot_scenario(s, m, stoppable);
    EXPECT_TRUE(stopped.stopped);
    EXPECT_EQ(stopped.sample_count, 1000);
    EXPECT_EQ(stopped.metrics.status, "stopped at t = 1 s");
  }
}

// Kept samples are bounded by their memory: the duration is named; the same run streamed is fine.
TEST(StreamingRun, KeptSamplesAreBoundedByMemory) {
  RobotScenario s = planar({{"simulation.duration", "0.2"}});
  s.simulation.max_memory_mb = 0.01;  // 201 samples of about 2 KB
  try {
    run_robot_scenario(s, Method::kDynamicsBased);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.duration = 0.2: keeps 201 samples"), std::string::npos) << e.what();
  }
  RunOptions stream;
  stream.keep_samples = false;
  EXPECT_EQ(run_robot_scenario(s, Method::kDynamicsBased, stream).sample_count, 201);
}

// Coulomb friction on the built-in wall: while DB-IC slides along the wall (|ydot| well above
// v_s) the tangential force is mu times the normal one and points along the motion (the force
// on the environment); without friction it is zero.
TEST(BuiltinPlant, CoulombFrictionAlongTheWallInTheLoop) {
  const RobotScenario s = planar({{"wall.friction", "0.3"}});
  const SimulationResult r = run_robot_scenario(s, Method::kDynamicsBased);
  int sliding = 0;
  for (const auto& x : r.samples) {
    if (!x.in_contact || std::abs(x.xdot(1)) < 1e-2) continue;
    ++sliding;
    EXPECT_NEAR(x.force(1), 0.3 * x.force(0) * x.xdot(1) / std::hypot(x.xdot(1), 1e-3), 1e-9 * x.force(0));
    EXPECT_GT(x.force(1) * x.xdot(1), 0.0);
    EXPECT_NEAR(std::abs(x.force(1)), 0.3 * x.force(0), 0.01 * 0.3 * x.force(0));
  }
  EXPECT_GT(sliding, 1000);
  const SimulationResult frictionless = run_robot_scenario(planar(), Method::kDynamicsBased);
  for (const auto& x : frictionless.samples) ASSERT_EQ(x.force(1), 0.0);
}

}  // namespace
}  // namespace impctl
