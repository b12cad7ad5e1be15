#include "impctl/yaml/robot_scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "field_reader.hpp"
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

constexpr const char* kTaskMatrix = "m x m matrix (m: the task's size): a number (times I), a diagonal of m or m rows of m";
constexpr const char* kJointMatrix = "n x n matrix (n: the arm's joints): a number (times I), a diagonal of n or n rows of n";
constexpr const char* kPerJoint = "a number (each joint) or one per joint [joint 1, ..., joint n]";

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

void add_tool_fields(std::vector<Field>& f, const std::string& section, PayloadParams RobotScenario::*tool,
                     const std::string& whose) {
  f.push_back({{section + ".mass", "kg", whose + "mass of the tool on the end effector", false, "number", ">= 0"},
               [tool](Ctx& c, const YAML::Node& n) { c.number(n, (c.s.*tool).mass); }});
  f.push_back({{section + ".com", "m", whose + "its centre of mass in E [x, y, z]", false, "[x, y, z]", "finite"},
               [tool](Ctx& c, const YAML::Node& n) {
                 Eigen::VectorXd v;
                 if (c.numbers(n, 3, v)) {
                   (c.s.*tool).com_E = v;
                 } else {
                   c.fail(n, "must be [x, y, z] in E [m]");
                 }
               }});
  f.push_back({{section + ".inertia", "kg m^2", whose + "its inertia about the centre of mass, in E's axes", false,
                "3 x 3 matrix: a number (times I), a diagonal of 3 or 3 rows of 3", "symmetric, positive semi-definite"},
               [tool](Ctx& c, const YAML::Node& n) { c.matrix(n, 3, (c.s.*tool).inertia_E); }});
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = [] {
    std::vector<Field> f;
    add_file_fields(f, "robot", &RobotScenario::robot_file, "true arm: ");
    add_file_fields(f, "controller_model", &RobotScenario::controller_file, "controllers' arm (default: robot): ");
    f.push_back({{"controller_model.mass_scale", "", "controllers' arm: every mass and inertia it believes, its tool's "
                  "included, times this factor (H and h scaled: an error eps_M = factor - 1 on the task-space inertia at "
                  "every pose; docs/tuning.md; default 1)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_mass_scale); }});
    f.push_back({{"controller_model.inertia_scale", "", "controllers' arm: its inertia H and Coriolis terms times this "
                  "factor, gravity as believed (the 1-D analysis's eps_M = factor - 1 alone; docs/tuning.md; default 1)", false,
                  "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_inertia_scale); }});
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
    add_tool_fields(f, "tool", &RobotScenario::tool, "true arm: ");
    add_tool_fields(f, "controller_tool", &RobotScenario::controller_tool, "controllers' belief (default: tool): ");
    const auto mat = [&](const char* key, const char* unit, const char* what, TaskMatrix ImpedanceParams::*member) {
      f.push_back({{key, unit, what, false, kTaskMatrix, "symmetric, positive definite"},
                   [member](Ctx& c, const YAML::Node& n) { c.matrix(n, c.m, c.s.impedance.*member); }});
    };
    mat("impedance.mass", "kg, kg m^2", "desired inertia M (rotational rows and columns in kg m^2)", &ImpedanceParams::mass);
    mat("impedance.damping", "N s/m, N m s/rad", "desired damping B", &ImpedanceParams::damping);
    mat("impedance.stiffness", "N/m, N m/rad", "desired stiffness K (rotational: on the rotation vector log(R_0 R^T))",
        &ImpedanceParams::stiffness);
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
    f.push_back({{"wall.point", "m", "a point of the wall plane in W [x, y, z]", false, "[x, y, z]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.point); }});
    f.push_back({{"wall.normal", "", "unit normal into the wall in W [nx, ny, nz]", false, "[x, y, z]", "a unit vector (to 1e-9)"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.normal); }});
    f.push_back({{"wall.stiffness", "N/m", "wall stiffness K_e", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.stiffness); }});
    f.push_back({{"wall.damping", "N s/m", "wall damping", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.damping); }});
    f.push_back({{"wall.friction", "", "Coulomb friction coefficient mu along the wall (0: none)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.friction); }});
    f.push_back({{"wall.friction_speed", "m/s", "the friction's regularisation speed v_s (wall.hpp)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.friction_speed); }});
    f.push_back({{"sensor.noise_std", "N", "force noise, per task coordinate (seeded)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.sensor.noise_std); }});
    f.push_back({{"sensor.cutoff_hz", "Hz", "first-order low-pass of the force (0: none)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.sensor.cutoff_hz); }});
    f.push_back({{"sensor.wrist", "", "a wrist force/torque sensor at E: it reads the true tool's weight and "
                  "sensor.offset; the controllers tare it at the start and compensate controller_tool's weight "
                  "(false: the contact wrench itself is read)", false, "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.wrist_sensor); }});
    f.push_back({{"sensor.offset", "N, N m", "the wrist sensor's offset [fx, fy, fz, nx, ny, nz] in E (taring removes it)",
                  false, "[fx, fy, fz, nx, ny, nz]", "finite"},
                 [](Ctx& c, const YAML::Node& n) {
                   Eigen::VectorXd v;
                   if (c.numbers(n, 6, v) && v.allFinite()) {
                     c.s.sensor_offset = v;
                   } else {
                     c.fail(n, "must be six finite numbers [fx, fy, fz, nx, ny, nz]");
                   }
                 }});
    const auto sim = [&](const char* name, const char* unit, const char* what, const char* bounds,
                         double SimulationSettings::*member) {
      f.push_back({{std::string("simulation.") + name, unit, what, false, "number", bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.*member); }});
    };
    sim("duration", "s", "simulated time", "> 0", &SimulationSettings::duration);
    sim("plant_step", "s", "RK4 step of the arm and of the ideal reference", "> 0", &SimulationSettings::plant_step);
    sim("control_period", "s", "controller sample time dt, a multiple of plant_step", "> 0",
        &SimulationSettings::control_period);
    sim("max_model_error", "m", "peak distance from the ideal impedance beyond which a run's status is \"far from the model\"",
        "> 0", &SimulationSettings::max_model_error);
    sim("max_model_orientation_error", "rad",
        "peak orientation error from the ideal impedance beyond which a run's status is \"far from the model\"", "> 0",
        &SimulationSettings::max_model_orientation_error);
    sim("max_plant_steps", "", "bound on one run's plant steps (duration / plant_step), checked before it starts", "> 0",
        &SimulationSettings::max_plant_steps);
    sim("max_memory_mb", "MB", "bound on the memory of one run's samples, checked before it starts", "> 0",
        &SimulationSettings::max_memory_mb);
    f.push_back({{"simulation.computation_delay", "", "whole control periods between measuring and applying", false,
                  "integer", "[0, 1000]"},
                 [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.simulation.computation_delay); }});
    const auto gains = [&](const char* section, InnerLoopParams RobotScenario::*loop, const char* who) {
      const std::string s = section;
      f.push_back({{s + ".p_gain", "1/s^2", std::string(who) + " inner loop's P (per unit inertia)", false, kJointMatrix,
                    "symmetric, positive semi-definite"},
                   [loop](Ctx& c, const YAML::Node& n) { c.matrix(n, c.n, (c.s.*loop).p_gain); }});
      f.push_back({{s + ".d_gain", "1/s", std::string(who) + " inner loop's D", false, kJointMatrix,
                    "symmetric, positive semi-definite"},
                   [loop](Ctx& c, const YAML::Node& n) { c.matrix(n, c.n, (c.s.*loop).d_gain); }});
      f.push_back({{s + ".acceleration_feedforward", "", std::string(who) + " inner loop adds qddot_d", false, "boolean", ""},
                   [loop](Ctx& c, const YAML::Node& n) { c.boolean(n, (c.s.*loop).acceleration_feedforward); }});
    };
    gains("pb", &RobotScenario::pb_loop, "PB-IC's");
    gains("im", &RobotScenario::im_loop, "IM-IC's");
    f.push_back({{"im.integration_step", "s", "IM-IC Delta t (0: the control period)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.im_step); }});
    const auto damping = [&](const char* name, const char* unit, const char* what, const char* bounds,
                             double JacobianDamping::*member) {
      f.push_back({{std::string("controllers.") + name, unit, what, false, "number", bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.jacobian_damping.*member); }});
    };
    damping("singular_region", "m", "epsilon_t: the translational rows' sigma_min below which J^-1 is damped", "> 0",
            &JacobianDamping::singular_region);
    damping("max_damping", "m", "lambda_t: their damping at a singular pose", ">= 0", &JacobianDamping::max_damping);
    damping("singular_region_rotation", "rad", "epsilon_r: the rotational rows' region", "> 0",
            &JacobianDamping::singular_region_rotation);
    damping("max_damping_rotation", "rad", "lambda_r", ">= 0", &JacobianDamping::max_damping_rotation);
    f.push_back({{"null_space.enabled", "", "DB-IC: a posture impedance in the task's null space (redundant arms)", false,
                  "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.null_space.enabled); }});
    const auto ns = [&](const char* name, const char* unit, const char* what, const char* bounds,
                        JointVector NullSpaceParams::*member) {
      f.push_back({{std::string("null_space.") + name, unit, what, false, kPerJoint, bounds},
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
    f.push_back({{"guard.enabled", "", "wrap the controller in GuardedController", false, "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.guard_enabled); }});
    f.push_back({{"guard.force_range", "N", "the sensor's force range: a larger |force| faults", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.force_range); }});
    f.push_back({{"guard.moment_range", "N m", "the sensor's moment range: a larger |moment| faults", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.moment_range); }});
    const auto joints = [&](const char* name, const char* unit, const char* what, const char* bounds,
                            JointVector GuardParams::*member) {
      f.push_back({{std::string("guard.") + name, unit, what, false, kPerJoint, bounds},
                   [member](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.guard.*member); }});
    };
    joints("max_torque", "N m", "per-joint torque limit (default: the model's effort limits)", "> 0", &GuardParams::max_torque);
    joints("max_torque_rate", "N m/s", "per-joint torque-rate limit", "> 0", &GuardParams::max_torque_rate);
    joints("max_reference_rate", "rad/s", "per-joint rate limit of q_d", "> 0", &GuardParams::max_reference_rate);
    f.push_back({{"start.q", "rad", "the start configuration, at rest, the end effector outside the wall", true, kPerJoint,
                  "within the joints' ranges"},
                 [](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.q_start); }});
    return f;
  }();
  return table;
}

std::vector<std::string> keys() {
  std::vector<std::string> k;
  for (const auto& f : fields()) k.push_back(f.info.key);
  return k;
}

YAML::Node value_of(const YAML::Node& root, const std::string& key) {
  const auto dot = key.find('.');
  const YAML::Node section = root[key.substr(0, dot)];
  if (!section.IsDefined() || !section.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return section[key.substr(dot + 1)];
}

bool given(const YAML::Node& root, const std::string& key) {
  const YAML::Node v = value_of(root, key);
  return v.IsDefined() && !v.IsNull();
}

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
  for (const std::string item : {"mass", "com", "inertia"}) {
    if (!given(root, "controller_tool." + item)) {
      if (item == "mass") s.controller_tool.mass = s.tool.mass;
      if (item == "com") s.controller_tool.com_E = s.tool.com_E;
      if (item == "inertia") s.controller_tool.inertia_E = s.tool.inertia_E;
    }
  }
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
  const auto tool = [&](const char* section, const PayloadParams& p) {
    return std::string(section) + ":\n  mass: " + n(p.mass) + "\n  com: " + list(p.com_E) +
           "\n  inertia: " + matrix(p.inertia_E) + "\n";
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
  os << tool("tool", s.tool) << tool("controller_tool", s.controller_tool);
  os << "task:\n  axes: " << s.axes.to_string() << "\n  slide_direction: " << list(s.task.slide_direction)
     << "\n  slide_length: " << n(s.task.slide_length) << "\n  depth: " << n(s.task.depth) << "\n  period: "
     << n(s.task.period) << "\n  start_time: " << n(s.task.start_time)
     << "\n  approach_time: " << n(s.task.approach_time) << "\n";
  os << "impedance:\n  mass: " << matrix(s.impedance.mass) << "\n  damping: " << matrix(s.impedance.damping)
     << "\n  stiffness: " << matrix(s.impedance.stiffness) << "\n  compliance_frame: [" << n(roll) << ", " << n(pitch)
     << ", " << n(yaw) << "]\n";
  os << "wall:\n  point: " << list(s.wall.point) << "\n  normal: " << list(s.wall.normal)
     << "\n  stiffness: " << n(s.wall.stiffness) << "\n  damping: " << n(s.wall.damping)
     << "\n  friction: " << n(s.wall.friction) << "\n  friction_speed: " << n(s.wall.friction_speed) << "\n";
  os << "sensor:\n  noise_std: " << n(s.sensor.noise_std) << "\n  cutoff_hz: " << n(s.sensor.cutoff_hz)
     << "\n  wrist: " << (s.wrist_sensor ? "true" : "false") << "\n  offset: " << list(s.sensor_offset) << "\n";
  os << "simulation:\n  duration: " << n(s.simulation.duration) << "\n  plant_step: " << n(s.simulation.plant_step)
     << "\n  control_period: " << n(s.simulation.control_period)
     << "\n  computation_delay: " << s.simulation.computation_delay
     << "\n  max_model_error: " << n(s.simulation.max_model_error)
     << "\n  max_model_orientation_error: " << n(s.simulation.max_model_orientation_error)
     << "\n  max_plant_steps: " << n(s.simulation.max_plant_steps) << "\n  max_memory_mb: " << n(s.simulation.max_memory_mb)
     << "\n";
  const auto loop = [&](const char* section, const InnerLoopParams& l) {
    os << section << ":\n  p_gain: " << matrix(l.p_gain) << "\n  d_gain: " << matrix(l.d_gain)
       << "\n  acceleration_feedforward: " << (l.acceleration_feedforward ? "true" : "false") << "\n";
  };
  loop("pb", s.pb_loop);
  loop("im", s.im_loop);
  os << "  integration_step: " << n(s.im_step) << "\n";
  const JacobianDamping& j = s.jacobian_damping;
  os << "controllers:\n  singular_region: " << n(j.singular_region) << "\n  max_damping: " << n(j.max_damping)
     << "\n  singular_region_rotation: " << n(j.singular_region_rotation)
     << "\n  max_damping_rotation: " << n(j.max_damping_rotation) << "\n";
  os << "null_space:\n  enabled: " << (s.null_space.enabled ? "true" : "false") << "\n  posture: "
     << list(s.null_space.posture) << "\n  stiffness: " << list(s.null_space.stiffness) << "\n  damping: "
     << list(s.null_space.damping) << "\n  projector: "
     << (s.null_space.projector == NullSpaceProjector::kKinematic ? "kinematic" : "dynamically_consistent") << "\n";
  os << "ik:\n  posture_gain: " << n(s.ik_posture_gain) << "\n";
  os << "guard:\n  enabled: " << (s.guard_enabled ? "true" : "false") << "\n  force_range: " << n(s.guard.force_range)
     << "\n  moment_range: " << n(s.guard.moment_range) << "\n  max_torque: " << list(s.guard.max_torque)
     << "\n  max_torque_rate: " << list(s.guard.max_torque_rate)
     << "\n  max_reference_rate: " << list(s.guard.max_reference_rate) << "\n";
  os << "start:\n  q: " << list(s.q_start) << "\n";
  return os.str();
}

}  // namespace impctl::yaml
