// impctl init (impctl/sim/initial_scenario.hpp, impctl/yaml/initial_scenario_file.hpp): the
// scenario it writes for each shipped arm, and for a robot file in MuJoCo Menagerie's layout,
// loads and runs without a fault under DB-IC, PB-IC and IM-IC on both plants, and its choices
// follow their stated rules (the wall in front of the start, M from the apparent mass, the
// file's "home" keyframe first).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "build_kind.hpp"
#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/initial_scenario_file.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace impctl {
namespace {

struct InitArm {
  std::string model, tip, site;
};

std::string init_source(const std::string& relative) { return std::string(IMPCTL_SOURCE_DIR) + "/" + relative; }

std::vector<InitArm> init_arms() {
  return {{init_source("models/panda.urdf"), "panda_link8", ""},
          {init_source("models/ur5e.urdf"), "tool0", ""},
          {init_source("models/iiwa14.urdf"), "iiwa_flange", ""},
          {init_source("tests/models/menagerie_layout/iiwa14.xml"), "", "attachment_site"}};
}

yaml::InitialScenarioFile init_for(const InitArm& arm, const InitialScenarioRequest& request = {}) {
  yaml::InitialScenarioOptions o;
  o.model = arm.model;
  o.tip = arm.tip;
  o.site = arm.site;
  o.request = request;
  ParamErrors errors;
  const auto f = yaml::initial_scenario_file(o, errors);
  std::string all;
  for (const auto& e : errors) all += e.message() + "\n";
  EXPECT_TRUE(f) << arm.model << ": " << all;
  return f ? *f : yaml::InitialScenarioFile{};
}

TEST(InitialScenario, TheScenarioItWritesRunsCleanlyOnEveryShippedArm) {
  for (const InitArm& arm : init_arms()) {
    const yaml::InitialScenarioFile f = init_for(arm);
    ASSERT_FALSE(f.text.empty()) << arm.model;
    EXPECT_FALSE(f.mjcf.empty()) << arm.model << ": every shipped arm has its MJCF twin";
    // the sanitizers' build runs the first contact only (the approach ends at 0.3 s)
    std::vector<yaml::Override> sets;
    if (test::kSanitizedBuild) sets.push_back({"simulation.duration", "0.6"});
    const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(f.text, arm.model).load(sets);
    std::string all;
    for (const auto& e : r.errors) all += e.message() + "\n";
    ASSERT_TRUE(r.ok()) << arm.model << ":\n" << all << f.text;
    EXPECT_TRUE(r.warnings.empty()) << arm.model;
    ParamErrors errors;
    const std::unique_ptr<Plant> mujoco = mujoco::make_mujoco_plant(r.scenario, errors);
    ASSERT_TRUE(mujoco) << arm.model;
    for (const Plant* plant : {static_cast<const Plant*>(nullptr), static_cast<const Plant*>(mujoco.get())}) {
      for (const Method m : {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel}) {
        const SimulationResult run = run_robot_scenario(r.scenario, m, {}, plant);
        const std::string what = arm.model + ", " + std::string(method_name(m)) + (plant ? ", MuJoCo" : ", built-in");
        EXPECT_EQ(run.metrics.status, "ok") << what;
        EXPECT_EQ(run.metrics.fault, "none") << what;
        EXPECT_EQ(run.metrics.contact_losses, 0) << what;
        EXPECT_EQ(run.metrics.ik_failed_cycles, 0) << what;
        EXPECT_GT(run.metrics.peak_force, 0.0) << what << ": the wall is reached";
        if (!test::kSanitizedBuild) {
          // the steady push within 1 % of the ideal impedance's (the springs in series)
          EXPECT_NEAR(run.metrics.steady_force, run.metrics.ideal_steady_force, 0.01 * run.metrics.ideal_steady_force)
              << what;
        }
      }
    }
  }
}

TEST(InitialScenario, ItsChoicesFollowTheirRules) {
  for (const InitArm& arm : init_arms()) {
    const yaml::InitialScenarioFile f = init_for(arm);
    const yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(f.text, arm.model).load();
    ASSERT_TRUE(r.ok()) << arm.model;
    const InitialScenario& s = f.scenario;
    const RobotModel& model = *r.scenario.robot_model;
    // the start pose within the joints' ranges, the wall 3 cm ahead of it along its normal
    for (int i = 0; i < model.joint_count(); ++i) {
      EXPECT_GE(s.q_start(i), model.joints()[static_cast<std::size_t>(i)].position_min) << arm.model;
      EXPECT_LE(s.q_start(i), model.joints()[static_cast<std::size_t>(i)].position_max) << arm.model;
    }
    RobotData d = model.make_data();
    model.compute(s.q_start, JointVector::Zero(model.joint_count()), d);
    EXPECT_NEAR((s.wall_point_W - d.X_WE.translation()).dot(s.approach_W), 0.03, 1e-12) << arm.model;
    EXPECT_NEAR(s.approach_W.z(), 0.0, 1e-12) << arm.model << ": the default approach is horizontal";
    EXPECT_NEAR(s.slide_W.dot(s.approach_W), 0.0, 1e-12) << arm.model;
    // M: Lambda's largest principal value, rounded up to two figures
    const TaskSpaceInertia lambda = task_space_inertia(d, TaskAxes::all());
    EXPECT_GE(s.mass_translation, s.lambda_translation) << arm.model;
    EXPECT_LE(s.mass_translation, 1.1 * s.lambda_translation) << arm.model;
    EXPECT_LE(s.lambda_translation, lambda.principal_values(0) + 1e-9) << arm.model;
    // the scenario states what was chosen: K = M w^2
    EXPECT_NEAR(r.scenario.impedance.stiffness(0, 0), s.mass_translation * 400.0, 1e-6 * s.mass_translation * 400.0);
    EXPECT_NEAR(r.scenario.q_start.norm(), s.q_start.norm(), 1e-12) << arm.model;
    EXPECT_GT(s.sigma_min, 0.1) << arm.model << ": well away from a singularity";
  }
  // the Menagerie file's own "home" keyframe is its start
  const yaml::InitialScenarioFile home = init_for(init_arms().back());
  EXPECT_EQ(home.scenario.start_rule, "the file's named pose 'home'");
  EXPECT_DOUBLE_EQ(home.scenario.q_start(1), 0.785398);
  // the rule is seeded: the same file, the same scenario
  EXPECT_EQ(init_for(init_arms()[1]).text, init_for(init_arms()[1]).text);
}

TEST(InitialScenario, BadRequestsNameTheirOption) {
  InitialScenarioRequest bad;
  bad.wall_distance = -0.1;
  bad.axes = TaskAxes::planar_xy();
  yaml::InitialScenarioOptions o;
  o.model = init_source("models/ur5e.urdf");
  o.tip = "tool0";
  o.request = bad;
  ParamErrors errors;
  EXPECT_FALSE(yaml::initial_scenario_file(o, errors));
  std::string all;
  for (const auto& e : errors) all += e.field + " ";
  EXPECT_NE(all.find("--wall-distance"), std::string::npos) << all;
  EXPECT_NE(all.find("--task"), std::string::npos) << all;
  // a wall the arm cannot reach: no pose carries the task
  errors.clear();
  o.request = {};
  o.request.wall_distance = 2.0;
  EXPECT_FALSE(yaml::initial_scenario_file(o, errors));
  ASSERT_FALSE(errors.empty());
  EXPECT_EQ(errors[0].field, "model");
  EXPECT_NE(errors[0].constraint.find("carries the task"), std::string::npos) << errors[0].message();
}

}  // namespace
}  // namespace impctl
