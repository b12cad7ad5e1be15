#include "impctl/yaml/scenario_config.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "impctl/robot_files/load_robot.hpp"
#include "field_reader.hpp"
#include "scenario_fields.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml {

namespace {

using detail::describe;
using detail::scalar_to_double;

// a field's reader with the planar scenario it fills
struct Ctx : detail::FieldReader {
  Ctx(PlanarScenario& scenario, ParamErrors& e, std::string k) : FieldReader(e, std::move(k)), s(scenario) {}
  PlanarScenario& s;
  int n = PlanarScenario::kJoints;    ///< the arm's joints
  int m = PlanarScenario::kTaskSize;  ///< the task's size
};

using Apply = std::function<void(Ctx&, const YAML::Node&)>;
struct Field {
  FieldInfo info;
  Apply apply;
};

// a robot section (robot. or controller_model.)
void add_robot_fields(std::vector<Field>& f, const std::string& prefix, PlanarTwoLinkParams& (*arm)(PlanarScenario&),
                      const std::string& whose) {
  const auto num = [&](const char* name, const char* unit, std::string what, const char* bounds,
                       double PlanarTwoLinkParams::*member) {
    f.push_back({{prefix + name, unit, whose + what, false, "number", bounds},
                 [arm, member](Ctx& c, const YAML::Node& n) { c.number(n, arm(c.s).*member); }});
  };
  num("link1_length", "m", "link 1 length l1 (Eq. 25)", "> 0", &PlanarTwoLinkParams::link1_length);
  num("link2_length", "m", "link 2 length l2", "> 0", &PlanarTwoLinkParams::link2_length);
  num("link1_mass", "kg", "link 1 mass m1", "> 0", &PlanarTwoLinkParams::link1_mass);
  num("link2_mass", "kg", "link 2 mass m2", "> 0", &PlanarTwoLinkParams::link2_mass);
  num("end_mass", "kg", "end load m_end, a point mass at the tip", ">= 0", &PlanarTwoLinkParams::end_mass);
  num("link1_com_ratio", "", "link 1 centre of mass / l1 (0.5: uniform)", "[0, 1]", &PlanarTwoLinkParams::link1_com_ratio);
  num("link2_com_ratio", "", "link 2 centre of mass / l2", "[0, 1]", &PlanarTwoLinkParams::link2_com_ratio);
  num("link1_gyration_ratio", "", "link 1 radius of gyration about its centre of mass / l1 (0.2887: slender rod)",
      ">= 0", &PlanarTwoLinkParams::link1_gyration_ratio);
  num("link2_gyration_ratio", "", "link 2 radius of gyration / l2", ">= 0", &PlanarTwoLinkParams::link2_gyration_ratio);
  f.push_back({{prefix + "gravity", "m/s^2", whose + "gravity in the base frame [gx, gy] (0: a horizontal plane)", false, "[a, b]", "finite"},
               [arm](Ctx& c, const YAML::Node& n) { c.vec2(n, arm(c.s).gravity); }});
}

PlanarTwoLinkParams& robot_of(PlanarScenario& s) { return s.robot; }
PlanarTwoLinkParams& belief_of(PlanarScenario& s) { return s.controller_model; }
RobotFileName& robot_file_of(PlanarScenario& s) { return s.robot_file; }
RobotFileName& belief_file_of(PlanarScenario& s) { return s.controller_file; }

// robot.model, .tip, .site (or controller_model.*): the arm from a URDF or an MJCF
void add_robot_file_fields(std::vector<Field>& f, const std::string& prefix, RobotFileName& (*file)(PlanarScenario&),
                           const std::string& whose) {
  f.push_back({{prefix + "model", "", whose + "a robot model file instead of the closed forms: a URDF (.urdf, through KDL) or "
                "an MJCF (.xml, through MuJoCo) of a two-joint arm, its path relative to the working directory "
                "(models/two_link.urdf); the section's closed-form keys may not be given with it",
                false, "path", "a URDF (.urdf), an MJCF (.xml) or paper-two-link"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, file(c.s).model); }});
  f.push_back({{prefix + "tip", "", whose + "the URDF's end-effector link", false, "name", "a link of " + prefix + "model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, file(c.s).tip); }});
  f.push_back({{prefix + "site", "", whose + "the MJCF's end-effector site", false, "name", "a site of " + prefix + "model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, file(c.s).site); }});
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    add_robot_file_fields(f, "robot.", &robot_file_of, "true arm: ");
    add_robot_fields(f, "robot.", &robot_of, "true arm: ");
    add_robot_file_fields(f, "controller_model.", &belief_file_of, "controllers' model (default: as robot): ");
    add_robot_fields(f, "controller_model.", &belief_of, "controllers' model (default: as robot): ");
    const auto task = [&](const char* name, const char* unit, const char* what, const char* bounds,
                          double ContactTaskParams::*m) {
      f.push_back({{std::string("task.") + name, unit, what, false, "number", bounds}, [m](Ctx& c, const YAML::Node& n) { c.number(n, c.s.task.*m); }});
    };
    task("x_outside", "m", "x_0 outside the wall (Fig. 4)", "finite", &ContactTaskParams::x_outside);
    task("x_inside", "m", "x_0 inside the wall", "finite", &ContactTaskParams::x_inside);
    task("y_low", "m", "lowest y_0", "finite", &ContactTaskParams::y_low);
    task("y_high", "m", "highest y_0", "finite", &ContactTaskParams::y_high);
    task("period", "s", "one cycle: inside and up, then outside and down", "> 0", &ContactTaskParams::period);
    task("start_time", "s", "rest at (x_outside, y_low) before the first cycle", ">= 0", &ContactTaskParams::start_time);
    f.push_back({{"start.elbow", "", "elbow branch of the start configuration: up or down", false, "one of up, down", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "up" || n.Scalar() == "down")) {
                     c.s.start_elbow = n.Scalar() == "up" ? ElbowBranch::kUp : ElbowBranch::kDown;
                   } else {
                     c.fail(n, "must be up or down");
                   }
                 }});
    detail::add_scenario_fields<Field, Ctx, PlanarScenario>(f);
    return f;
  }();
  return table;
}

std::vector<std::string> keys() {
  std::vector<std::string> k;
  for (const auto& f : fields()) k.push_back(f.info.key);
  return k;
}

// robot.model and controller_model.model: load the files; the closed-form keys of a section that
// names a file are errors (they would be silently ignored)
void load_robot_files(const YAML::Node& root, ScenarioLoadResult& result) {
  PlanarScenario& s = result.scenario;
  const auto given = [&](const std::string& section, const std::string& key) {
    const YAML::Node sec = root[section];
    return sec.IsDefined() && sec.IsMap() && sec[key].IsDefined() && !sec[key].IsNull();
  };
  const auto load = [&](const std::string& section, const RobotFileName& name, std::shared_ptr<const RobotModel>& out) {
    const bool named = given(section, "model");
    if (!named) {
      for (const char* key : {"tip", "site"}) {
        if (given(section, key)) {
          result.errors.push_back({section + "." + key, describe(root[section][key]), "needs " + section + ".model"});
        }
      }
      return false;
    }
    for (const auto& f : fields()) {
      const std::string& key = f.info.key;
      if (key.rfind(section + ".", 0) != 0) continue;
      const std::string item = key.substr(section.size() + 1);
      if (item != "model" && item != "tip" && item != "site" && item != "mass_scale" && item != "inertia_scale" && given(section, item)) {
        result.errors.push_back({key, describe(root[section][item]),
                                 "the arm is " + section + ".model (" + name.model + "); its parameters come from the file"});
      }
    }
    robot_files::RobotSource source;
    source.model = name.model;
    source.tip = name.tip;
    source.site = name.site;
    robot_files::RobotLoadResult loaded = robot_files::load_robot(source, section + ".");
    result.errors.insert(result.errors.end(), loaded.errors.begin(), loaded.errors.end());
    out = loaded.model;
    return true;
  };
  const bool robot_named = load("robot", s.robot_file, s.robot_model);
  const bool belief_named = load("controller_model", s.controller_file, s.controller_robot_model);
  if (robot_named && !belief_named) {
    // the controllers believe the true arm, as controller_model defaults to robot
    const YAML::Node belief = root["controller_model"];
    const std::size_t scale_given = (given("controller_model", "mass_scale") ? 1 : 0) +
                                    (given("controller_model", "inertia_scale") ? 1 : 0);
    if (belief.IsDefined() && belief.IsMap() && belief.size() > scale_given) {
      result.errors.push_back({"controller_model", describe(belief),
                               "with robot.model, give controller_model.model too (or leave controller_model out: the "
                               "controllers then believe robot.model)"});
    }
    s.controller_robot_model = s.robot_model;
    s.controller_file = s.robot_file;
  }
}

}  // namespace

const std::vector<FieldInfo>& scenario_fields() {
  static const std::vector<FieldInfo> infos = [] {
    std::vector<FieldInfo> v;
    for (const auto& f : fields()) v.push_back(f.info);
    return v;
  }();
  return infos;
}

ScenarioSource ScenarioSource::from_file(const std::string& path) {
  ScenarioSource source;
  source.origin_ = path;
  if (auto text = detail::read_text_file(path, "scenario", source.source_errors_)) source.text_ = std::move(*text);
  return source;
}

ScenarioSource ScenarioSource::from_string(std::string_view yaml_text, std::string origin) {
  ScenarioSource source;
  source.text_ = std::string(yaml_text);
  source.origin_ = std::move(origin);
  return source;
}

ScenarioLoadResult ScenarioSource::load(const std::vector<Override>& overrides) const {
  ScenarioLoadResult result;
  result.errors = source_errors_;
  if (!result.errors.empty()) return result;
  bool parsed = false;
  const std::vector<std::string> all_keys = keys();
  const YAML::Node root = detail::parse_with_overrides(text_, origin_, overrides, all_keys, result.errors, parsed);
  if (!parsed) return result;
  if (!root.IsMap()) {
    result.errors.push_back({"(document)", describe(root), "must be a mapping of sections"});
    return result;
  }

  detail::check_known_keys(root, all_keys, result.errors);

  // the fields, in table order; controller_model starts as the robot once robot.* is read
  bool belief_copied = false;
  for (const auto& f : fields()) {
    const std::string& key = f.info.key;
    if (!belief_copied && key.rfind("controller_model.", 0) == 0) {
      result.scenario.controller_model = result.scenario.robot;
      belief_copied = true;
    }
    const auto dot = key.find('.');
    const YAML::Node section = root[key.substr(0, dot)];
    if (!section.IsDefined() || !section.IsMap()) continue;
    const YAML::Node value = section[key.substr(dot + 1)];
    if (!value.IsDefined() || value.IsNull()) continue;
    Ctx ctx{result.scenario, result.errors, key};
    try {
      f.apply(ctx, value);
    } catch (const YAML::Exception& e) {  // a last line: every known path reports instead of throwing
      result.errors.push_back({key, describe(value), "could not be read: " + std::string(e.what())});
    }
  }
  load_robot_files(root, result);
  detail::default_believed_tool(root, result.scenario);
  // values that did not parse kept their valid defaults: no duplicate reports
  const ParamErrors invalid = result.scenario.validate();
  result.errors.insert(result.errors.end(), invalid.begin(), invalid.end());
  if (result.errors.empty()) result.warnings = discrete_time_warnings(result.scenario);
  return result;
}

std::string to_yaml(const PlanarScenario& s) {
  const auto n = [](double v) { return format_number(v); };
  const auto v2 = [&](const Eigen::Vector2d& v) { return "[" + n(v.x()) + ", " + n(v.y()) + "]"; };
  const auto list = [](const auto& v) { return detail::yaml_list(Eigen::VectorXd(v)); };
  // a diagonal matrix as its diagonal, any other as its rows
  const auto m2 = [](const auto& m) { return detail::yaml_matrix(Eigen::MatrixXd(m)); };
  std::ostringstream os;
  const auto arm = [&](const char* name, const PlanarTwoLinkParams& p) {
    os << name << ":\n"
       << "  link1_length: " << n(p.link1_length) << "\n  link2_length: " << n(p.link2_length) << "\n"
       << "  link1_mass: " << n(p.link1_mass) << "\n  link2_mass: " << n(p.link2_mass) << "\n"
       << "  end_mass: " << n(p.end_mass) << "\n"
       << "  link1_com_ratio: " << n(p.link1_com_ratio) << "\n  link2_com_ratio: " << n(p.link2_com_ratio) << "\n"
       << "  link1_gyration_ratio: " << n(p.link1_gyration_ratio) << "\n"
       << "  link2_gyration_ratio: " << n(p.link2_gyration_ratio) << "\n"
       << "  gravity: " << v2(p.gravity) << "\n";
  };
  const auto file = [&](const char* name, const RobotFileName& f) {
    os << name << ":\n  model: " << f.model << "\n";
    if (!f.tip.empty()) os << "  tip: " << f.tip << "\n";
    if (!f.site.empty()) os << "  site: " << f.site << "\n";
  };
  if (s.robot_file.model.empty()) {
    arm("robot", s.robot);
  } else {
    file("robot", s.robot_file);
  }
  bool belief_printed = true;
  if (s.controller_file.model.empty()) {
    arm("controller_model", s.controller_model);
  } else if (s.controller_file.model != s.robot_file.model || s.controller_file.tip != s.robot_file.tip ||
             s.controller_file.site != s.robot_file.site) {
    file("controller_model", s.controller_file);
  } else {
    belief_printed = false;
  }
  if (s.controller_mass_scale != 1.0 || s.controller_inertia_scale != 1.0) {
    if (!belief_printed) os << "controller_model:\n";
    if (s.controller_mass_scale != 1.0) os << "  mass_scale: " << n(s.controller_mass_scale) << "\n";
    if (s.controller_inertia_scale != 1.0) os << "  inertia_scale: " << n(s.controller_inertia_scale) << "\n";
  }
  os << "task:\n  x_outside: " << n(s.task.x_outside) << "\n  x_inside: " << n(s.task.x_inside)
     << "\n  y_low: " << n(s.task.y_low) << "\n  y_high: " << n(s.task.y_high) << "\n  period: " << n(s.task.period)
     << "\n  start_time: " << n(s.task.start_time) << "\n";
  os << detail::scenario_fields_yaml(s, PlanarScenario::kTaskSize, m2, list, "");
  os << "start:\n  elbow: " << (s.start_elbow == ElbowBranch::kUp ? "up" : "down") << "\n";
  return os.str();
}

}  // namespace impctl::yaml
