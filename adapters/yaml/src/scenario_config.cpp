#include "impctl/yaml/scenario_config.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "impctl/robot_files/load_robot.hpp"
#include "field_reader.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml {

namespace {

using detail::describe;
using detail::scalar_to_double;

// a field's reader with the planar scenario it fills
struct Ctx : detail::FieldReader {
  Ctx(PlanarScenario& scenario, ParamErrors& e, std::string k) : FieldReader(e, std::move(k)), s(scenario) {}
  PlanarScenario& s;
};

// the planar task: m = 2 task coordinates, n = 2 joints (the loader's shapes come from these)
constexpr int kTask = PlanarScenario::kTaskSize;
constexpr int kJoints = PlanarScenario::kJoints;
constexpr const char* kMatrixType = "m x m matrix (m = 2, the task's size): a number (times I), a diagonal [a, b] or rows [[a, b], [c, d]]";
constexpr const char* kJointMatrixType = "n x n matrix (n = 2 joints): a number (times I), a diagonal [a, b] or rows [[a, b], [c, d]]";
constexpr const char* kPerJointType = "a number (each joint) or one per joint [joint 1, ..., joint n]";
// a PD law per unit inertia needs P and D symmetric and positive semi-definite (InnerLoopParams)
constexpr const char* kGainBounds = "symmetric, positive semi-definite";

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
    f.push_back({{"controller_model.mass_scale", "", "controllers' model: every mass and inertia it believes times this "
                  "factor, after the keys above or the file (H and h scaled: an error eps_M = factor - 1 on the task-space "
                  "inertia at every pose; docs/tuning.md; default 1)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_mass_scale); }});
    f.push_back({{"controller_model.inertia_scale", "", "controllers' model: its inertia H and Coriolis terms times this "
                  "factor, gravity as believed (the 1-D analysis's eps_M = factor - 1 alone; docs/tuning.md; default 1)", false,
                  "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_inertia_scale); }});
    const auto mat = [&](const std::string& key, const char* unit, const char* what, TaskMatrix ImpedanceParams::*m) {
      f.push_back({{key, unit, what, false, kMatrixType, "symmetric, positive definite"}, [m](Ctx& c, const YAML::Node& n) { c.matrix(n, kTask, c.s.impedance.*m); }});
    };
    mat("impedance.mass", "kg", "desired inertia M (Eq. 26)", &ImpedanceParams::mass);
    mat("impedance.damping", "N s/m", "desired damping B", &ImpedanceParams::damping);
    mat("impedance.stiffness", "N/m", "desired stiffness K", &ImpedanceParams::stiffness);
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
    f.push_back({{"wall.point", "m", "a point of the wall plane in W [x, y, z] ([x, y]: z = 0)", false, "[x, y, z]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.point); }});
    f.push_back({{"wall.normal", "", "unit normal into the wall in W [nx, ny, nz] ([nx, ny]: nz = 0)", false, "[x, y, z]", "a unit vector (to 1e-9)"},
                 [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.normal); }});
    f.push_back({{"wall.stiffness", "N/m", "wall stiffness K_e (Sec. 5.1)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.stiffness); }});
    f.push_back({{"wall.damping", "N s/m", "wall damping", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.damping); }});
    f.push_back({{"wall.friction", "", "Coulomb friction coefficient mu along the wall (0: none)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.friction); }});
    f.push_back({{"wall.friction_speed", "m/s", "the friction's regularisation speed v_s (wall.hpp)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.friction_speed); }});
    f.push_back({{"sensor.noise_std", "N", "force noise, per axis (seeded)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.sensor.noise_std); }});
    f.push_back({{"sensor.cutoff_hz", "Hz", "first-order low-pass of the force (0: none)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.sensor.cutoff_hz); }});
    f.push_back({{"sensor.delay_samples", "", "force measurement delay in control periods", false, "integer", "[0, 10000]"},
                 [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.sensor.delay_samples); }});
    f.push_back({{"sensor.seed", "", "seed of the noise", false, "integer", "[0, 1000000000]"}, [](Ctx& c, const YAML::Node& n) {
                   double seed = 0.0;
                   if (!c.number(n, seed)) return;
                   if (!(seed >= 0.0 && seed <= 1e9 && seed == std::floor(seed))) {
                     c.fail(n, "must be an integer in [0, 1000000000]");
                     return;
                   }
                   c.s.sensor.seed = static_cast<std::uint64_t>(seed);
                 }});
    f.push_back({{"simulation.duration", "s", "simulated time", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.duration); }});
    f.push_back({{"simulation.plant_step", "s", "RK4 step of the arm and of the ideal reference", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.plant_step); }});
    f.push_back({{"simulation.control_period", "s", "controller sample time dt, a multiple of plant_step", false, "number", "> 0, a whole multiple of simulation.plant_step (to 1e-9 relative)"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.control_period); }});
    f.push_back({{"simulation.computation_delay", "", "whole control periods between measuring and applying", false, "integer", "[0, 1000]"},
                 [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.simulation.computation_delay); }});
    f.push_back({{"simulation.divergence_speed", "m/s", "end-effector speed that stops a run as diverged", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.divergence_speed); }});
    f.push_back({{"simulation.max_model_error", "m", "peak distance from the ideal impedance beyond which a run's status is \"far from the model\"", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.max_model_error); }});
    f.push_back({{"simulation.max_plant_steps", "", "bound on one run's plant steps (duration / plant_step), checked before it starts", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.max_plant_steps); }});
    f.push_back({{"simulation.max_memory_mb", "MB", "bound on the memory of one run's samples, checked before it starts", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.max_memory_mb); }});
    const auto loop = [&](const std::string& m, InnerLoopParams PlanarScenario::*l, const char* eq) {
      f.push_back({{m + ".p_gain", "1/s^2", std::string("inner-loop P, joint space (") + eq + ")", false, kJointMatrixType, kGainBounds},
                   [l](Ctx& c, const YAML::Node& n) { c.matrix(n, kJoints, (c.s.*l).p_gain); }});
      f.push_back({{m + ".d_gain", "1/s", "inner-loop D, joint space", false, kJointMatrixType, kGainBounds},
                   [l](Ctx& c, const YAML::Node& n) { c.matrix(n, kJoints, (c.s.*l).d_gain); }});
      f.push_back({{m + ".acceleration_feedforward", "", "qddot_d in the inner loop (false: as an industrial servo)", false, "boolean", ""},
                   [l](Ctx& c, const YAML::Node& n) { c.boolean(n, (c.s.*l).acceleration_feedforward); }});
    };
    loop("pb", &PlanarScenario::pb_loop, "Eq. 27");
    f.push_back({{"pb.model_integration", "", "PB-IC's model over one control period: exact, rk4, semi_implicit_euler, euler", false, "one of euler, semi_implicit_euler, rk4, exact", ""},
                 [](Ctx& c, const YAML::Node& n) { c.scheme(n, c.s.pb_scheme); }});
    loop("im", &PlanarScenario::im_loop, "Eq. 27");
    f.push_back({{"im.integration_step", "s", "IM-IC Delta t (0: the control period)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.im_step); }});
    f.push_back({{"im.predictor", "", "IM-IC's one-step integration: exact, rk4, semi_implicit_euler, euler", false, "one of euler, semi_implicit_euler, rk4, exact", ""},
                 [](Ctx& c, const YAML::Node& n) { c.scheme(n, c.s.im_scheme); }});
    f.push_back({{"start.elbow", "", "elbow branch of the start configuration: up or down", false, "one of up, down", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "up" || n.Scalar() == "down")) {
                     c.s.start_elbow = n.Scalar() == "up" ? ElbowBranch::kUp : ElbowBranch::kDown;
                   } else {
                     c.fail(n, "must be up or down");
                   }
                 }});
    f.push_back({{"controllers.singular_region", "m",
                  "epsilon: below this smallest singular value of J, J^-1 is damped (damped_inverse.hpp)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.jacobian_damping.singular_region); }});
    f.push_back({{"controllers.max_damping", "m", "lambda_max: the damping of J^-1 at a singular pose", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.jacobian_damping.max_damping); }});
    f.push_back({{"guard.enabled", "", "wrap the controller in GuardedController (off in the paper's scenarios)", false, "boolean", ""},
                 [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.guard_enabled); }});
    f.push_back({{"guard.period_tolerance", "", "allowed deviation of a time step from whole control periods, in periods", false, "number", "(0, 0.5)"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.period_tolerance); }});
    f.push_back({{"guard.max_missed_cycles", "", "whole control periods that may be skipped between two cycles", false, "integer", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.guard.max_missed_cycles); }});
    f.push_back({{"guard.max_measurement_age", "s", "watchdog: older measurements fault (stale)", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.max_measurement_age); }});
    f.push_back({{"guard.force_range", "N", "the force sensor's range: a larger |F_int| faults", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.force_range); }});
    f.push_back({{"guard.moment_range", "N m", "the sensor's moment range, for a task with orientation: a larger |moment| faults", false, "number", "> 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.moment_range); }});
    f.push_back({{"guard.stuck_force_samples", "", "identical non-zero force readings that mean a stuck sensor (0: off)", false, "integer", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.guard.stuck_force_samples); }});
    const auto joints = [&](const char* name, const char* unit, const char* what, const char* bounds,
                            JointVector GuardParams::*m) {
      f.push_back({{std::string("guard.") + name, unit, what, false, kPerJointType, bounds},
                   [m](Ctx& c, const YAML::Node& n) { c.per_joint(n, kJoints, c.s.guard.*m); }});
    };
    joints("max_torque", "N m", "per-joint torque limit", "> 0", &GuardParams::max_torque);
    joints("max_torque_rate", "N m/s", "per-joint torque-rate limit (also from zero after a reset)", "> 0", &GuardParams::max_torque_rate);
    joints("max_reference_rate", "rad/s", "per-joint rate limit of the joint reference q_d", "> 0", &GuardParams::max_reference_rate);
    joints("hold_damping", "N m s/rad", "D_hold of the fault hold tau = [K_hold (q_hold - q)] - D_hold qdot", ">= 0",
           &GuardParams::hold_damping);
    f.push_back({{"guard.hold", "", "the fault hold: damping (tau = -D_hold qdot) or reference (a spring to the last safe q)",
                  false, "one of damping, reference", ""},
                 [](Ctx& c, const YAML::Node& n) {
                   if (n.IsScalar() && (n.Scalar() == "damping" || n.Scalar() == "reference")) {
                     c.s.guard.hold_mode = n.Scalar() == "damping" ? HoldMode::kDamping : HoldMode::kReference;
                   } else {
                     c.fail(n, "must be one of damping, reference");
                   }
                 }});
    joints("hold_stiffness", "N m/rad", "K_hold of the reference hold", ">= 0", &GuardParams::hold_stiffness);
    joints("joint_min", "rad", "lowest plausible measured q (-inf: none); below it faults", "below guard.joint_max",
           &GuardParams::joint_min);
    joints("joint_max", "rad", "highest plausible measured q (inf: none)", "above guard.joint_min", &GuardParams::joint_max);
    f.push_back({{"fault.kind", "", "measurement fault to inject (docs/reliability.md)", false, "one of " + sensor_fault_keys(), ""},
                 [](Ctx& c, const YAML::Node& n) {
                   const auto k = n.IsScalar() ? sensor_fault_from_key(n.Scalar()) : std::nullopt;
                   if (k) {
                     c.s.fault.kind = *k;
                   } else {
                     c.fail(n, "must be one of " + sensor_fault_keys());
                   }
                 }});
    f.push_back({{"fault.time", "s", "onset of the injected fault", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.fault.time); }});
    f.push_back({{"fault.duration", "s", "how long it acts (0: one sample, or to the end for stuck, stale, dropped, jump)", false, "number", ">= 0"},
                 [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.fault.duration); }});
    f.push_back({{"fault.spike", "N", "force_spike: added to F_int, one per task coordinate [Fx, Fy] (default 2e4 each); time_jump: its first entry [s]", false, "[a, b]", "finite"},
                 [](Ctx& c, const YAML::Node& n) { c.task_vector(n, kTask, c.s.fault.spike); }});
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
  os << "impedance:\n  mass: " << m2(s.impedance.mass) << "\n  damping: " << m2(s.impedance.damping)
     << "\n  stiffness: " << m2(s.impedance.stiffness) << "\n";
  os << "task:\n  x_outside: " << n(s.task.x_outside) << "\n  x_inside: " << n(s.task.x_inside)
     << "\n  y_low: " << n(s.task.y_low) << "\n  y_high: " << n(s.task.y_high) << "\n  period: " << n(s.task.period)
     << "\n  start_time: " << n(s.task.start_time) << "\n";
  os << "wall:\n  point: " << list(s.wall.point) << "\n  normal: " << list(s.wall.normal)
     << "\n  stiffness: " << n(s.wall.stiffness) << "\n  damping: " << n(s.wall.damping)
     << "\n  friction: " << n(s.wall.friction) << "\n  friction_speed: " << n(s.wall.friction_speed) << "\n";
  os << "sensor:\n  noise_std: " << n(s.sensor.noise_std) << "\n  cutoff_hz: " << n(s.sensor.cutoff_hz)
     << "\n  delay_samples: " << s.sensor.delay_samples << "\n  seed: " << s.sensor.seed << "\n";
  os << "simulation:\n  duration: " << n(s.simulation.duration) << "\n  plant_step: " << n(s.simulation.plant_step)
     << "\n  control_period: " << n(s.simulation.control_period)
     << "\n  computation_delay: " << s.simulation.computation_delay
     << "\n  divergence_speed: " << n(s.simulation.divergence_speed)
     << "\n  max_model_error: " << n(s.simulation.max_model_error)
     << "\n  max_plant_steps: " << n(s.simulation.max_plant_steps) << "\n  max_memory_mb: " << n(s.simulation.max_memory_mb)
     << "\n";
  const auto loop = [&](const char* name, const InnerLoopParams& l) {
    os << name << ":\n  p_gain: " << m2(l.p_gain) << "\n  d_gain: " << m2(l.d_gain)
       << "\n  acceleration_feedforward: " << (l.acceleration_feedforward ? "true" : "false") << "\n";
  };
  loop("pb", s.pb_loop);
  os << "  model_integration: " << scheme_key(s.pb_scheme) << "\n";
  loop("im", s.im_loop);
  os << "  integration_step: " << n(s.im_step) << "\n  predictor: " << scheme_key(s.im_scheme) << "\n";
  os << "start:\n  elbow: " << (s.start_elbow == ElbowBranch::kUp ? "up" : "down") << "\n";
  os << "controllers:\n  singular_region: " << n(s.jacobian_damping.singular_region)
     << "\n  max_damping: " << n(s.jacobian_damping.max_damping) << "\n";
  const GuardParams& g = s.guard;
  os << "guard:\n  enabled: " << (s.guard_enabled ? "true" : "false") << "\n  period_tolerance: " << n(g.period_tolerance)
     << "\n  max_missed_cycles: " << g.max_missed_cycles << "\n  max_measurement_age: " << n(g.max_measurement_age)
     << "\n  force_range: " << n(g.force_range) << "\n  moment_range: " << n(g.moment_range)
     << "\n  stuck_force_samples: " << g.stuck_force_samples
     << "\n  max_torque: " << list(g.max_torque) << "\n  max_torque_rate: " << list(g.max_torque_rate)
     << "\n  max_reference_rate: " << list(g.max_reference_rate) << "\n  hold_damping: " << list(g.hold_damping)
     << "\n  hold: " << (g.hold_mode == HoldMode::kDamping ? "damping" : "reference")
     << "\n  hold_stiffness: " << list(g.hold_stiffness) << "\n  joint_min: " << list(g.joint_min)
     << "\n  joint_max: " << list(g.joint_max) << "\n";
  os << "fault:\n  kind: " << sensor_fault_key(s.fault.kind) << "\n  time: " << n(s.fault.time)
     << "\n  duration: " << n(s.fault.duration) << "\n  spike: " << list(s.fault.spike_for(PlanarScenario::kTaskSize)) << "\n";
  return os.str();
}

}  // namespace impctl::yaml
