// The paper's contact task with the two-link arm read from a file: models/two_link.urdf through
// KDL and models/two_link.xml through MuJoCo, in place of the closed forms, for the true arm and
// the controllers' arm. Every metric of every paper scenario, for every method, must be the
// closed forms' (contact losses exactly, the rest to the golden test's tolerance): the arm is
// the same, so the runs are, whichever library computes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "config_text.hpp"
#include "model_text.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

std::string source_path(const std::string& rel) { return std::string(IMPCTL_SOURCE_DIR) + "/" + rel; }

using test::read_text;
using test::replace_all;

/// the scenario's text without its robot: and controller_model: sections
std::string without_arm_sections(const std::string& yaml) {
  std::stringstream in(yaml), out;
  std::string line;
  bool skipping = false;
  while (std::getline(in, line)) {
    const bool top_level = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top_level) skipping = line.rfind("robot:", 0) == 0 || line.rfind("controller_model:", 0) == 0;
    if (!skipping) out << line << "\n";
  }
  return out.str();
}

/// the two-link arm with its end load changed: link 2 and the load merged as in the shipped
/// files (models/two_link.urdf's comment), written as a URDF or an MJCF next to the test
std::string arm_with_load(double end_mass, bool mjcf) {
  const double m2 = 5.0, l2 = 0.3, c2 = 0.15;
  const double m2p = m2 + end_mass;
  const double c2p = (m2 * c2 + end_mass * l2) / m2p;
  const double i2p = m2 * l2 * l2 / 12.0 + m2 * (c2 - c2p) * (c2 - c2p) + end_mass * (l2 - c2p) * (l2 - c2p);
  char com[64], mass[64], inertia[64];
  std::snprintf(com, sizeof com, "%.17g", c2p);
  std::snprintf(mass, sizeof mass, "%.17g", m2p);
  std::snprintf(inertia, sizeof inertia, "%.17g", i2p);
  std::string text = read_text(source_path(mjcf ? "models/two_link.xml" : "models/two_link.urdf"));
  if (mjcf) {
    text = replace_all(text, R"(<inertial pos="0.21666666666666667 0 0" mass="9" diaginertia="0.0875 0.0875 0.0875"/>)",
                       std::string("<inertial pos=\"") + com + " 0 0\" mass=\"" + mass + "\" diaginertia=\"" + inertia +
                           " " + inertia + " " + inertia + "\"/>");
  } else {
    text = replace_all(text, R"(<origin xyz="0.21666666666666667 0 0" rpy="0 0 0"/>)",
                       std::string("<origin xyz=\"") + com + " 0 0\" rpy=\"0 0 0\"/>");
    text = replace_all(text, R"(<mass value="9"/>)", std::string("<mass value=\"") + mass + "\"/>");
    text = replace_all(text, R"(ixx="0.0875" ixy="0" ixz="0" iyy="0.0875" iyz="0" izz="0.0875")",
                       std::string("ixx=\"") + inertia + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + inertia + "\" iyz=\"0\" izz=\"" +
                           inertia + "\"");
  }
  EXPECT_NE(text.find((mjcf ? "mass=\"" : "<mass value=\"") + std::string(mass) + "\""), std::string::npos)
      << "the load's edit did not apply";
  const std::string path = testing::TempDir() + "/two_link_load_" + std::to_string(static_cast<int>(end_mass)) +
                           (mjcf ? ".xml" : ".urdf");
  std::ofstream(path) << text;
  return path;
}

std::string arm_section(const std::string& section, const std::string& file, bool mjcf) {
  return section + ":\n  model: " + file + "\n  " + (mjcf ? "site" : "tip") + ": tip\n";
}

struct Case {
  std::string config;    ///< configs/paper-2d-*.yaml
  double true_load;      ///< its robot.end_mass
  double believed_load;  ///< its controller_model.end_mass
  bool mjcf;             ///< MuJoCo (else KDL)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.config << " through " << (c.mjcf ? "MuJoCo" : "KDL"); }

std::string name_of(const testing::TestParamInfo<Case>& info) {
  std::string n = info.param.config.substr(info.param.config.find("paper-2d-") + 9);
  n = n.substr(0, n.size() - 5) + (info.param.mjcf ? "_mujoco" : "_kdl");
  for (char& ch : n) {
    if (ch == '-') ch = '_';
  }
  return n;
}

class ScenarioFromFiles : public testing::TestWithParam<Case> {};

TEST_P(ScenarioFromFiles, GivesTheClosedFormsMetrics) {
  const Case& c = GetParam();
  const std::string text = test::config_text(c.config);
  const auto analytic = yaml::ScenarioSource::from_string(text, c.config).load();
  ASSERT_TRUE(analytic.ok()) << analytic.errors[0].message();
  ASSERT_EQ(test::true_arm(analytic.scenario).end_mass, c.true_load);
  ASSERT_EQ(test::believed_arm(analytic.scenario).end_mass, c.believed_load);

  std::string files = without_arm_sections(text) + arm_section("robot", arm_with_load(c.true_load, c.mjcf), c.mjcf);
  if (c.believed_load != c.true_load) {
    files += arm_section("controller_model", arm_with_load(c.believed_load, c.mjcf), c.mjcf);
  }
  const auto from_files = yaml::ScenarioSource::from_string(files, c.config + " with files").load();
  ASSERT_TRUE(from_files.ok()) << from_files.errors[0].message();
  ASSERT_TRUE(from_files.scenario.robot_model && from_files.scenario.controller_robot_model);

  double largest = 0.0;  // the largest relative difference, printed (docs/robots.md quotes it)
  for (const Method m : {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel}) {
    const RunMetrics a = run_robot_scenario(analytic.scenario, m).metrics;
    const RunMetrics b = run_robot_scenario(from_files.scenario, m).metrics;
    const std::string what = std::string(method_name(m)) + " on " + c.config;
    EXPECT_EQ(a.status, b.status) << what;
    EXPECT_EQ(a.contact_losses, b.contact_losses) << what;
    EXPECT_EQ(a.ideal_contact_losses, b.ideal_contact_losses) << what;
    // the golden test's comparison (tests/test_cli.cpp)
    const auto near = [&](double x, double y, const char* metric) {
      EXPECT_NEAR(y, x, test::kGoldenRelTol * std::abs(x) + test::kNumericAbsTol) << what << ": " << metric;
      if (x != 0.0) largest = std::max(largest, std::abs(x - y) / std::abs(x));
    };
    near(a.rms_impedance_error, b.rms_impedance_error, "rms_impedance_error");
    near(a.peak_impedance_error, b.peak_impedance_error, "peak_impedance_error");
    near(a.time_out_of_contact, b.time_out_of_contact, "time_out_of_contact");
    near(a.peak_force, b.peak_force, "peak_force");
    near(a.steady_force, b.steady_force, "steady_force");
    near(a.peak_torque, b.peak_torque, "peak_torque");
    near(a.ideal_peak_force, b.ideal_peak_force, "model_peak_force");
  }
  std::printf("%s through %s: metrics within %.1e relative of the closed forms'\n", c.config.c_str(),
              c.mjcf ? "MuJoCo" : "KDL", largest);
}

INSTANTIATE_TEST_SUITE_P(
    Paper, ScenarioFromFiles,
    testing::Values(Case{"configs/paper-2d-nominal.yaml", 4, 4, false}, Case{"configs/paper-2d-nominal.yaml", 4, 4, true},
                    Case{"configs/paper-2d-double-load.yaml", 8, 4, false},
                    Case{"configs/paper-2d-double-load.yaml", 8, 4, true},
                    Case{"configs/paper-2d-double-load-fast-approach.yaml", 8, 4, false},
                    Case{"configs/paper-2d-double-load-fast-approach.yaml", 8, 4, true},
                    Case{"configs/paper-2d-double-stiffness.yaml", 4, 4, false},
                    Case{"configs/paper-2d-double-stiffness.yaml", 4, 4, true},
                    Case{"configs/paper-2d-double-stiffness-servo.yaml", 4, 4, false},
                    Case{"configs/paper-2d-double-stiffness-servo.yaml", 4, 4, true}),
    name_of);

// --- what the scenario loader says about robot files

// the text over the paper's nominal scenario
yaml::ScenarioLoadResult load_on_nominal(const std::string& yaml) {
  return yaml::ScenarioSource::from_string(test::on_paper_nominal(yaml)).load();
}
ParamErrors load_errors(const std::string& yaml) { return load_on_nominal(yaml).errors; }

bool names(const ParamErrors& errors, const std::string& field, const std::string& text) {
  for (const auto& e : errors) {
    if (e.field == field && e.message().find(text) != std::string::npos) return true;
  }
  return false;
}

std::string all(const ParamErrors& errors) {
  std::string s;
  for (const auto& e : errors) s += e.message() + "\n";
  return s;
}

TEST(ScenarioRobotFiles, ErrorsNameTheField) {
  const std::string urdf = source_path("models/two_link.urdf");
  ParamErrors e = load_errors("robot:\n  model: " + urdf + "\n  tip: tip\n  end_mass: 8\n");
  EXPECT_TRUE(names(e, "robot.end_mass", "is a key of paper-two-link; the arm is robot.model")) << all(e);
  EXPECT_TRUE(names(e, "robot.end_mass", "its parameters come from the file")) << all(e);
  e = load_errors("robot:\n  model: " + urdf + "\n  tip: tip\ncontroller_model:\n  end_mass: 4\n");
  EXPECT_TRUE(names(e, "controller_model.end_mass", "give controller_model.model: paper-two-link")) << all(e);
  e = load_errors("robot:\n  model: paper-two-link\n  tip: tip\n");
  EXPECT_TRUE(names(e, "robot.tip", "is for a robot file; robot.model is paper-two-link")) << all(e);
  e = yaml::ScenarioSource::from_string("robot:\n  tip: tip\ntask: {axes: 'x,y'}\nstart: {q: [0, -1]}\n").load().errors;
  EXPECT_TRUE(names(e, "robot.model", "required")) << all(e);
  e = load_errors("robot:\n  model: " + source_path("models/panda.urdf") + "\n  tip: panda_link8\n");
  EXPECT_TRUE(names(e, "start.elbow", "is for a two-joint arm (robot.model has 7)")) << all(e);
  e = load_errors("robot:\n  model: " + urdf + "\n  tip: link9\n");
  EXPECT_TRUE(names(e, "robot.tip", "link9: must name a link")) << all(e);
  e = load_errors("robot:\n  model: " + urdf + "\n  site: tip\n");
  EXPECT_TRUE(names(e, "robot.site", "is for an MJCF")) << all(e);
}

TEST(ScenarioRobotFiles, TheControllersBelieveTheFileByDefaultAndTheYamlRoundTrips) {
  const std::string xml = source_path("models/two_link.xml");
  const auto r = load_on_nominal("robot:\n  model: " + xml + "\n  site: tip\n");
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_EQ(r.scenario.controller_robot_model, r.scenario.robot_model);
  const std::string text = yaml::to_yaml(r.scenario);
  EXPECT_NE(text.find("robot:\n  model: " + xml + "\n  site: tip\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("link1_length"), std::string::npos) << text;
  const auto again = yaml::ScenarioSource::from_string(text).load();
  ASSERT_TRUE(again.ok()) << all(again.errors);
  EXPECT_EQ(yaml::to_yaml(again.scenario), text);
}

// controller_model.mass_scale: the controllers' arm believed s times as heavy (every mass and
// inertia). On the closed forms that is the three masses times s, given key by key: the same
// runs to round-off. With robot.model alone the key is the one controller_model key allowed
// (the controllers believe the file, scaled), and it survives the YAML's round trip.
TEST(ScenarioRobotFiles, ControllerMassScaleIsTheBeliefWithEveryMassScaled) {
  const std::string base = "simulation:\n  duration: 1\n";
  const auto scaled = load_on_nominal(base + "controller_model:\n  mass_scale: 1.5\n");
  const auto keyed = load_on_nominal(base + "controller_model:\n  link1_mass: 12\n  link2_mass: 7.5\n  end_mass: 6\n");
  const auto nominal = load_on_nominal(base);
  ASSERT_TRUE(scaled.ok() && keyed.ok() && nominal.ok()) << all(scaled.errors) << all(keyed.errors);
  for (Method m : kAllMethods) {
    const RunMetrics a = run_robot_scenario(scaled.scenario, m).metrics;
    const RunMetrics b = run_robot_scenario(keyed.scenario, m).metrics;
    const RunMetrics c = run_robot_scenario(nominal.scenario, m).metrics;
    EXPECT_NEAR(a.rms_impedance_error, b.rms_impedance_error, 1e-9 * b.rms_impedance_error) << method_name(m);
    EXPECT_NEAR(a.peak_force, b.peak_force, 1e-9 * b.peak_force) << method_name(m);
    // and the scale does act: the believed arm 1.5 times heavy is not the nominal run
    EXPECT_GT(std::abs(a.rms_impedance_error - c.rms_impedance_error), 0.1 * c.rms_impedance_error) << method_name(m);
  }
  EXPECT_TRUE(names(load_errors("controller_model:\n  mass_scale: 0\n"), "controller_model.mass_scale", "> 0"));
  EXPECT_TRUE(names(load_errors("controller_model:\n  inertia_scale: -1\n"), "controller_model.inertia_scale", "> 0"));
  // the planar arm has no gravity: the inertia alone is every term
  const auto inertial = load_on_nominal(base + "controller_model:\n  inertia_scale: 1.5\n");
  ASSERT_TRUE(inertial.ok()) << all(inertial.errors);
  const RunMetrics pb_inertial = run_robot_scenario(inertial.scenario, Method::kPositionBased).metrics;
  const RunMetrics pb_scaled = run_robot_scenario(scaled.scenario, Method::kPositionBased).metrics;
  EXPECT_NEAR(pb_inertial.rms_impedance_error, pb_scaled.rms_impedance_error, 1e-9 * pb_scaled.rms_impedance_error);

  const std::string urdf = source_path("models/two_link.urdf");
  const auto file = load_on_nominal("robot:\n  model: " + urdf + "\n  tip: tip\ncontroller_model:\n  mass_scale: 2\n");
  ASSERT_TRUE(file.ok()) << all(file.errors);
  EXPECT_EQ(file.scenario.controller_robot_model, file.scenario.robot_model);
  EXPECT_EQ(file.scenario.controller_mass_scale, 2.0);
  const std::string text = yaml::to_yaml(file.scenario);
  EXPECT_NE(text.find("controller_model:\n  mass_scale: 2\n"), std::string::npos) << text;
  const auto again = yaml::ScenarioSource::from_string(text).load();
  ASSERT_TRUE(again.ok()) << all(again.errors);
  EXPECT_EQ(again.scenario.controller_mass_scale, 2.0);
}

}  // namespace
}  // namespace impctl
