#include "impctl/yaml/robot_scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "field_reader.hpp"
#include "scenario_fields.hpp"
#include "impctl/robot/so3.hpp"
#include "impctl/robot_files/load_robot.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml {

namespace {

using detail::describe;

// a field's reader with the scenario it fills, the arm's joints n and the task's size m
struct Ctx : detail::FieldReader {
  Ctx(RobotScenario& scenario, ParamErrors& e, std::string k, int joints, int task)
      : FieldReader(e, std::move(k)), s(scenario), n(joints), m(task) {}
  RobotScenario& s;
  int n;
  int m;
  // roll, pitch, yaw [rad] about W's x, y, z (URDF's rpy): R = Rz(yaw) Ry(pitch) Rx(roll)
  bool rpy(const YAML::Node& node, Eigen::Matrix3d& out) {
    Eigen::VectorXd v;
    if (numbers(node, 3, v) && v.allFinite()) {
      out = (Eigen::AngleAxisd(v(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v(1), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(v(0), Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
      return true;
    }
    fail(node, "must be [roll, pitch, yaw] in rad (as a URDF's rpy)");
    return false;
  }
};

using Apply = std::function<void(Ctx&, const YAML::Node&)>;
struct Field {
  FieldInfo info;
  Apply apply;
  bool structural = false;  ///< read first: the robot files and the task's axes size the rest
};

using detail::kPerJointType;

void add_file_fields(std::vector<Field>& f, const std::string& section, RobotFileName RobotScenario::*file,
                     const std::string& whose) {
  f.push_back({{section + ".model", "", whose + "a URDF (.urdf, through KDL) or an MJCF (.xml, through MuJoCo), its path "
                "relative to the working directory", section == "robot", "path", "a URDF (.urdf) or an MJCF (.xml)"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).model); }, true});
  f.push_back({{section + ".tip", "", whose + "the URDF's end-effector link", false, "name", "a link of " + section + ".model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).tip); }, true});
  f.push_back({{section + ".site", "", whose + "the MJCF's end-effector site", false, "name", "a site of " + section + ".model"},
               [file](Ctx& c, const YAML::Node& n) { c.text(n, (c.s.*file).site); }, true});
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    add_file_fields(f, "robot", &RobotScenario::robot_file, "true arm: ");
    add_file_fields(f, "controller_model", &RobotScenario::controller_file, "controllers' arm (default: robot): ");
    f.push_back({{"robot.mjcf", "", "the true arm as an MJCF, for --plant mujoco (default: robot.model if it is an MJCF), "
                  "its path relative to the working directory", false, "path", "an MJCF (.xml) of the same arm"},
                 [](Ctx& c, const YAML::Node& n) { c.text(n, c.s.mujoco_file.model); }, true});
    f.push_back({{"robot.mjcf_site", "", "robot.mjcf's end-effector site (default: robot.site, or robot.tip)", false, "name",
                  "a site of robot.mjcf"},
                 [](Ctx& c, const YAML::Node& n) { c.text(n, c.s.mujoco_file.site); }, true});
    f.push_back({{"task.axes", "", "the end effector's coordinates under impedance control: x,y,z (translation) or "
                  "x,y,z,rx,ry,rz (the full pose on SE(3))", true, "axes", "translation, or all three rotations with it"},
                 [](Ctx& c, const YAML::Node& n) {
                   const auto axes = n.IsScalar() ? TaskAxes::parse(n.Scalar()) : std::nullopt;
                   if (axes && axes->unsupported_reason().empty()) {
                     c.s.axes = *axes;
                   } else {
                     c.fail(n, "must be axes among x, y, z, rx, ry, rz, each once, with all of rx, ry, rz or none");
                   }
                 },
                 true});
    f.push_back({{"impedance.compliance_frame", "rad", "the frame C that M, B, K are given in: [roll, pitch, yaw] of R_WC "
                  "(K acts as R K R^T; [0, 0, 0]: the base frame)", false, "[roll, pitch, yaw]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.rpy(n, c.s.impedance.compliance_rotation); }});
    f.push_back({{"task.slide_direction", "", "the sliding direction s along the wall, in W (made perpendicular to "
                  "wall.normal)", false, "[x, y, z]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.task.slide_direction); }});
    const auto task = [&](const char* name, const char* unit, const char* what, const char* bounds,
                          double WallSlideTaskParams::*member) {
      f.push_back({{std::string("task.") + name, unit, what, false, "number", bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.task.*member); }});
    };
    task("slide_length", "m", "how far x_0 slides along the wall in each cycle's first half", ">= 0",
         &WallSlideTaskParams::slide_length);
    task("depth", "m", "x_0's depth beyond the wall plane while inside", "finite", &WallSlideTaskParams::depth);
    task("period", "s", "one cycle: inside and sliding, then outside and returning", "> 0", &WallSlideTaskParams::period);
    task("start_time", "s", "rest at the start pose before the first cycle", ">= 0", &WallSlideTaskParams::start_time);
    task("approach_time", "s", "x_0's ramp along the wall normal, in and out (0: a step, as Fig. 4)",
         "[0, task.period / 2)", &WallSlideTaskParams::approach_time);
    f.push_back({{"null_space.enabled", "", "DB-IC: a posture impedance in the task's null space (redundant arms)", false,
                  "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.null_space.enabled); }});
    const auto ns = [&](const char* name, const char* unit, const char* what, const char* bounds,
                        JointVector NullSpaceParams::*member) {
      f.push_back({{std::string("null_space.") + name, unit, what, false, kPerJointType, bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.null_space.*member); }});
    };
    ns("posture", "rad", "q_ns (default: start.q)", "finite", &NullSpaceParams::posture);
    ns("stiffness", "N m/rad", "K_ns", ">= 0", &NullSpaceParams::stiffness);
    ns("damping", "N m s/rad", "D_ns", ">= 0", &NullSpaceParams::damping);
    f.push_back({{"null_space.projector", "", "dynamically_consistent (Khatib; the default) or kinematic", false,
                  "one of dynamically_consistent, kinematic", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "dynamically_consistent" || n.Scalar() == "kinematic")) {
                     c.s.null_space.projector = n.Scalar() == "kinematic" ? NullSpaceProjector::kKinematic
                                                                          : NullSpaceProjector::kDynamicallyConsistent;
                   } else {
                     c.fail(n, "must be one of dynamically_consistent, kinematic");
                   }
                 }});
    f.push_back({{"ik.posture_gain", "", "PB-IC's and IM-IC's IK on a redundant arm: the fraction of the error to "
                  "null_space.posture removed per cycle, in the null space (0: the minimum-norm step, which drifts)",
                  false, "number", "[0, 1]"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.ik_posture_gain); }});
    f.push_back({{"start.q", "rad", "the start configuration, at rest, the end effector outside the wall", true, kPerJointType,
                  "within the joints' ranges"},
                 [](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.q_start); }});
    detail::add_scenario_fields<Field, Ctx, RobotScenario>(f);
    return f;
  }();
  return table;
}

std::vector<std::string> keys() {
  std::vector<std::string> k;
  for (const auto& f : fields()) k.push_back(f.info.key);
  return k;
}

using detail::given;
using detail::value_of;

// the fields of one pass; every problem names its field
void apply(const YAML::Node& root, bool structural, RobotScenarioLoadResult& result, int n, int m) {
  for (const auto& f : fields()) {
    if (f.structural != structural) continue;
    const YAML::Node value = value_of(root, f.info.key);
    if (!value.IsDefined() || value.IsNull()) {
      if (f.info.required) result.errors.push_back({f.info.key, detail::kMissing, "required: " + f.info.description});
      continue;
    }
    Ctx ctx(result.scenario, result.errors, f.info.key, n, m);
    try {
      f.apply(ctx, value);
    } catch (const YAML::Exception& e) {
      result.errors.push_back({f.info.key, describe(value), "could not be read: " + std::string(e.what())});
    }
  }
}

std::shared_ptr<const RobotModel> load_file(const RobotFileName& name, const std::string& section, ParamErrors& errors) {
  robot_files::RobotSource source;
  source.model = name.model;
  source.tip = name.tip;
  source.site = name.site;
  robot_files::RobotLoadResult loaded = robot_files::load_robot(source, section + ".");
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  return loaded.model;
}

}  // namespace

const std::vector<FieldInfo>& robot_scenario_fields() {
  static const std::vector<FieldInfo> infos = [] {
    std::vector<FieldInfo> v;
    for (const auto& f : fields()) v.push_back(f.info);
    return v;
  }();
  return infos;
}

std::optional<std::string> read_scenario_text(const std::string& path, ParamErrors& errors) {
  return detail::read_text_file(path, "scenario", errors);
}

bool is_robot_scenario(std::string_view yaml_text) {
  try {
    const YAML::Node root = YAML::Load(std::string(yaml_text));
    return root.IsMap() && given(root, "task.axes");
  } catch (const YAML::Exception&) {
    return false;  // the planar loader reports the syntax error
  }
}

RobotScenarioLoadResult load_robot_scenario(std::string_view yaml_text, const std::string& origin,
                                            const std::vector<Override>& overrides) {
  RobotScenarioLoadResult result;
  bool parsed = false;
  const std::vector<std::string> all_keys = keys();
  const YAML::Node root =
      detail::parse_with_overrides(std::string(yaml_text), origin, overrides, all_keys, result.errors, parsed);
  if (!parsed) return result;
  if (!root.IsMap()) {
    result.errors.push_back({"(document)", describe(root), "must be a mapping of sections"});
    return result;
  }
  detail::check_known_keys(root, all_keys, result.errors);
  // pass 1: the arm's files and the task's axes, which size everything else
  const std::size_t before = result.errors.size();
  apply(root, true, result, 0, 0);
  RobotScenario& s = result.scenario;
  if (result.errors.size() > before) return result;
  s.robot_model = load_file(s.robot_file, "robot", result.errors);
  if (given(root, "controller_model.model")) {
    s.controller_robot_model = load_file(s.controller_file, "controller_model", result.errors);
  } else {
    for (const char* key : {"controller_model.tip", "controller_model.site"}) {
      if (given(root, key)) result.errors.push_back({key, describe(value_of(root, key)), "needs controller_model.model"});
    }
    s.controller_file = s.robot_file;
  }
  if (result.errors.size() > before || !s.robot_model) return result;
  // the defaults sized for n joints and m task coordinates
  const int n = s.robot_model->joint_count();
  const int m = s.axes.size();
  s.impedance = ImpedanceParams::identity(m);
  s.pb_loop = InnerLoopParams::zero(n);
  s.im_loop = InnerLoopParams::zero(n);
  s.guard = GuardParams::for_model(*s.robot_model);
  s.null_space.stiffness = JointVector::Zero(n);
  s.null_space.damping = JointVector::Zero(n);
  // pass 2, then what defaults to what was read
  apply(root, false, result, n, m);
  detail::default_believed_tool(root, s);
  if (!given(root, "null_space.posture")) s.null_space.posture = s.q_start;
  if (result.errors.empty()) {
    const ParamErrors invalid = s.validate();
    result.errors.insert(result.errors.end(), invalid.begin(), invalid.end());
  }
  return result;
}

std::string to_yaml(const RobotScenario& s) {
  const auto n = [](double v) { return format_number(v); };
  const auto list = [](const auto& v) { return detail::yaml_list(Eigen::VectorXd(v)); };
  const auto matrix = [](const auto& m) { return detail::yaml_matrix(Eigen::MatrixXd(m)); };
  const auto file = [&](const char* section, const RobotFileName& f) {
    std::string text = std::string(section) + ":\n  model: " + f.model + "\n";
    if (!f.tip.empty()) text += "  tip: " + f.tip + "\n";
    if (!f.site.empty()) text += "  site: " + f.site + "\n";
    return text;
  };
  // R_WC as [roll, pitch, yaw]: R = Rz(y) Ry(p) Rx(r)
  const Eigen::Matrix3d& r = s.impedance.compliance_rotation;
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2)), yaw = std::atan2(r(1, 0), r(0, 0));
  std::ostringstream os;
  os << file("robot", s.robot_file);
  if (!s.mujoco_file.model.empty()) os << "  mjcf: " << s.mujoco_file.model << "\n";
  if (!s.mujoco_file.site.empty()) os << "  mjcf_site: " << s.mujoco_file.site << "\n";
  os << file("controller_model", s.controller_file);
  if (s.controller_mass_scale != 1.0) os << "  mass_scale: " << n(s.controller_mass_scale) << "\n";
  if (s.controller_inertia_scale != 1.0) os << "  inertia_scale: " << n(s.controller_inertia_scale) << "\n";
  os << "task:\n  axes: " << s.axes.to_string() << "\n  slide_direction: " << list(s.task.slide_direction)
     << "\n  slide_length: " << n(s.task.slide_length) << "\n  depth: " << n(s.task.depth) << "\n  period: "
     << n(s.task.period) << "\n  start_time: " << n(s.task.start_time)
     << "\n  approach_time: " << n(s.task.approach_time) << "\n";
  os << detail::scenario_fields_yaml(s, s.axes.size(), matrix, list,
                                     "  compliance_frame: [" + n(roll) + ", " + n(pitch) + ", " + n(yaw) + "]\n");
  os << "null_space:\n  enabled: " << (s.null_space.enabled ? "true" : "false") << "\n  posture: "
     << list(s.null_space.posture) << "\n  stiffness: " << list(s.null_space.stiffness) << "\n  damping: "
     << list(s.null_space.damping) << "\n  projector: "
     << (s.null_space.projector == NullSpaceProjector::kKinematic ? "kinematic" : "dynamically_consistent") << "\n";
  os << "ik:\n  posture_gain: " << n(s.ik_posture_gain) << "\n";
  os << "start:\n  q: " << list(s.q_start) << "\n";
  return os.str();
}

}  // namespace impctl::yaml
