#pragma once
// The scenario table's field type and reader (Field, Ctx), and the part of the one table of
// scenario keys that does not depend on the arm's kind or the task's start: the tools, the
// controllers' model scaling, the impedance, the wall, the force sensor (the wrist sensor's
// too), the simulation, the inner loops and their schemes, the Jacobian's damping, the guard and
// the injected fault. Each key's unit, bounds and meaning are here, and its reading, and its
// writing back to YAML. scenario_config.cpp adds the arm's, the task's and the start's keys and
// is the one loader. Internal to the YAML adapter.

#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "field_reader.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/sim/sensor_fault.hpp"
#include "impctl/yaml/field_info.hpp"
#include "yaml_util.hpp"

namespace impctl::yaml::detail {

inline constexpr const char* kTaskMatrixType =
    "m x m matrix (m: the task's size): a number (times I), a diagonal of m or m rows of m";
inline constexpr const char* kJointMatrixType =
    "n x n matrix (n: the arm's joints): a number (times I), a diagonal of n or n rows of n";
inline constexpr const char* kPerJointType = "a number (each joint) or one per joint [joint 1, ..., joint n]";

// The closed forms' parameters of the paper's arm as the file gives them (robot.* and
// controller_model.*, read before the models are made)
struct TwoLinkKeys {
  PlanarTwoLinkParams robot, belief;
};

// a field's reader with the scenario it fills, the arm's joints n and the task's size m
struct Ctx : detail::FieldReader {
  Ctx(RobotScenario& scenario, TwoLinkKeys& arms, ParamErrors& e, std::string k, int joints, int task)
      : FieldReader(e, std::move(k)), s(scenario), two_link(arms), n(joints), m(task) {}
  RobotScenario& s;
  TwoLinkKeys& two_link;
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


/// the value of `key` ("section.item") in the document, undefined when not there
inline YAML::Node value_of(const YAML::Node& root, const std::string& key) {
  const auto dot = key.find('.');
  const YAML::Node section = root[key.substr(0, dot)];
  if (!section.IsDefined() || !section.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return section[key.substr(dot + 1)];
}

/// the document gives `key` a value
inline bool given(const YAML::Node& root, const std::string& key) {
  const YAML::Node v = value_of(root, key);
  return v.IsDefined() && !v.IsNull();
}

/// controller_tool's items that the document does not give are tool's: a file states how the
/// controllers' belief differs
inline void default_believed_tool(const YAML::Node& root, RobotScenario& s) {
  if (!given(root, "controller_tool.mass")) s.controller_tool.mass = s.tool.mass;
  if (!given(root, "controller_tool.com")) s.controller_tool.com_E = s.tool.com_E;
  if (!given(root, "controller_tool.inertia")) s.controller_tool.inertia_E = s.tool.inertia_E;
}

inline void add_tool_fields(std::vector<Field>& f, const std::string& section, PayloadParams RobotScenario::*tool, const std::string& whose) {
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

inline void add_model_scale_fields(std::vector<Field>& f) {
  f.push_back({{"controller_model.mass_scale", "", "controllers' model: every mass and inertia it believes (its tool's "
                "included) times this factor, after the files or the closed forms (H and h scaled: an error eps_M = "
                "factor - 1 on the task-space inertia at every pose; docs/tuning.md; default 1)", false, "number", "> 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_mass_scale); }});
  f.push_back({{"controller_model.inertia_scale", "", "controllers' model: its inertia H and Coriolis terms times this "
                "factor, gravity as believed (the 1-D analysis's eps_M = factor - 1 alone; docs/tuning.md; default 1)",
                false, "number", "> 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.controller_inertia_scale); }});
}

inline void add_impedance_fields(std::vector<Field>& f) {
  const auto mat = [&](const char* key, const char* unit, const char* what, TaskMatrix ImpedanceParams::*member) {
    f.push_back({{key, unit, what, false, kTaskMatrixType, "symmetric, positive definite"},
                 [member](Ctx& c, const YAML::Node& n) { c.matrix(n, c.m, c.s.impedance.*member); }});
  };
  mat("impedance.mass", "kg, kg m^2", "desired inertia M (Eq. 26; rotational rows and columns in kg m^2)", &ImpedanceParams::mass);
  mat("impedance.damping", "N s/m, N m s/rad", "desired damping B", &ImpedanceParams::damping);
  mat("impedance.stiffness", "N/m, N m/rad", "desired stiffness K (rotational: on the rotation vector log(R_0 R^T))",
      &ImpedanceParams::stiffness);
}

inline void add_wall_and_sensor_fields(std::vector<Field>& f) {
  f.push_back({{"wall.point", "m", "a point of the wall plane in W [x, y, z] ([x, y]: z = 0)", false, "[x, y, z]", "finite"},
               [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.point); }});
  f.push_back({{"wall.normal", "", "unit normal into the wall in W [nx, ny, nz] ([nx, ny]: nz = 0)", false, "[x, y, z]",
                "a unit vector (to 1e-9)"},
               [](Ctx& c, const YAML::Node& n) { c.in_world(n, c.s.wall.normal); }});
  const auto wall = [&](const char* name, const char* unit, const char* what, const char* bounds, double WallParams::*member) {
    f.push_back({{std::string("wall.") + name, unit, what, false, "number", bounds},
                 [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.wall.*member); }});
  };
  wall("stiffness", "N/m", "wall stiffness K_e (1e5 N/m in Sec. 5.1, 2e5 in Sec. 5.4)", "> 0", &WallParams::stiffness);
  wall("damping", "N s/m", "wall damping", ">= 0", &WallParams::damping);
  wall("friction", "", "Coulomb friction coefficient mu along the wall (0: none)", ">= 0", &WallParams::friction);
  wall("friction_speed", "m/s", "the friction's regularisation speed v_s (wall.hpp)", "> 0", &WallParams::friction_speed);
  f.push_back({{"sensor.noise_std", "N", "force noise, per task coordinate (seeded)", false, "number", ">= 0"},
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
  f.push_back({{"sensor.wrist", "", "a wrist force/torque sensor at E: it reads the true tool's weight (if any) and "
                "sensor.offset; the controllers tare it at the start and compensate the believed tool's weight "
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
}

inline void add_simulation_fields(std::vector<Field>& f) {
  const auto sim = [&](const char* name, const char* unit, const char* what, const char* bounds,
                       double SimulationSettings::*member) {
    f.push_back({{std::string("simulation.") + name, unit, what, false, "number", bounds},
                 [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.simulation.*member); }});
  };
  sim("duration", "s", "simulated time", "> 0", &SimulationSettings::duration);
  sim("plant_step", "s", "RK4 step of the arm and of the ideal impedance", "> 0", &SimulationSettings::plant_step);
  sim("control_period", "s", "controller sample time dt, a multiple of plant_step",
      "> 0, a whole multiple of simulation.plant_step (to 1e-9 relative)", &SimulationSettings::control_period);
  f.push_back({{"simulation.computation_delay", "", "whole control periods between measuring and applying", false,
                "integer", "[0, 1000]"},
               [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.simulation.computation_delay); }});
  sim("divergence_speed", "m/s", "end-effector speed that stops a run as diverged", "> 0", &SimulationSettings::divergence_speed);
  sim("max_model_error", "m", "peak distance from the ideal impedance beyond which a run's status is \"far from the model\"",
      "> 0", &SimulationSettings::max_model_error);
  sim("max_model_orientation_error", "rad",
      "a task with orientation: the peak orientation error from the ideal impedance beyond which a run's status is "
      "\"far from the model\"", "> 0", &SimulationSettings::max_model_orientation_error);
  sim("max_plant_steps", "", "bound on one run's plant steps (duration / plant_step), checked before it starts", "> 0",
      &SimulationSettings::max_plant_steps);
  sim("max_memory_mb", "MB", "bound on the memory of one run's samples, checked before it starts", "> 0",
      &SimulationSettings::max_memory_mb);
}

inline void add_loop_fields(std::vector<Field>& f) {
  const auto gains = [&](const std::string& section, InnerLoopParams RobotScenario::*loop, const char* who) {
    f.push_back({{section + ".p_gain", "1/s^2", std::string(who) + " inner loop's P, joint space, per unit inertia (Eq. 27)",
                  false, kJointMatrixType, "symmetric, positive semi-definite"},
                 [loop](Ctx& c, const YAML::Node& n) { c.matrix(n, c.n, (c.s.*loop).p_gain); }});
    f.push_back({{section + ".d_gain", "1/s", std::string(who) + " inner loop's D", false, kJointMatrixType,
                  "symmetric, positive semi-definite"},
                 [loop](Ctx& c, const YAML::Node& n) { c.matrix(n, c.n, (c.s.*loop).d_gain); }});
    f.push_back({{section + ".acceleration_feedforward", "", std::string(who) + " inner loop adds qddot_d (false: as an "
                  "industrial servo)", false, "boolean", ""},
                 [loop](Ctx& c, const YAML::Node& n) { c.boolean(n, (c.s.*loop).acceleration_feedforward); }});
  };
  gains("pb", &RobotScenario::pb_loop, "PB-IC's");
  f.push_back({{"pb.model_integration", "", "PB-IC's model over one control period: exact, rk4, semi_implicit_euler, euler",
                false, "one of euler, semi_implicit_euler, rk4, exact", ""},
               [](Ctx& c, const YAML::Node& n) { c.scheme(n, c.s.pb_scheme); }});
  gains("im", &RobotScenario::im_loop, "IM-IC's");
  f.push_back({{"im.integration_step", "s", "IM-IC Delta t (0: the control period)", false, "number", ">= 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.im_step); }});
  f.push_back({{"im.predictor", "", "IM-IC's one-step integration: exact, rk4, semi_implicit_euler, euler", false,
                "one of euler, semi_implicit_euler, rk4, exact", ""},
               [](Ctx& c, const YAML::Node& n) { c.scheme(n, c.s.im_scheme); }});
  const auto damping = [&](const char* name, const char* unit, const char* what, const char* bounds,
                           double JacobianDamping::*member) {
    f.push_back({{std::string("controllers.") + name, unit, what, false, "number", bounds},
                 [member](Ctx& c, const YAML::Node& n) { c.number(n, c.s.jacobian_damping.*member); }});
  };
  damping("singular_region", "m", "epsilon_t: below this smallest singular value of J's translational rows, J^-1 is "
          "damped (damped_inverse.hpp)", "> 0", &JacobianDamping::singular_region);
  damping("max_damping", "m", "lambda_t: their damping at a singular pose", ">= 0", &JacobianDamping::max_damping);
  damping("singular_region_rotation", "rad", "epsilon_r: the rotational rows' region (a task with orientation)", "> 0",
          &JacobianDamping::singular_region_rotation);
  damping("max_damping_rotation", "rad", "lambda_r", ">= 0", &JacobianDamping::max_damping_rotation);
}

inline void add_guard_fields(std::vector<Field>& f) {
  f.push_back({{"guard.enabled", "", "wrap the controller in GuardedController (off in the paper's scenarios)", false,
                "boolean", ""},
               [](Ctx& c, const YAML::Node& n) { c.boolean(n, c.s.guard_enabled); }});
  f.push_back({{"guard.period_tolerance", "", "allowed deviation of a time step from whole control periods, in periods",
                false, "number", "(0, 0.5)"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.period_tolerance); }});
  f.push_back({{"guard.max_missed_cycles", "", "whole control periods that may be skipped between two cycles", false,
                "integer", ">= 0"},
               [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.guard.max_missed_cycles); }});
  f.push_back({{"guard.max_measurement_age", "s", "watchdog: older measurements fault (stale)", false, "number", "> 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.max_measurement_age); }});
  f.push_back({{"guard.force_range", "N", "the force sensor's range: a larger |F_int| faults", false, "number", "> 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.force_range); }});
  f.push_back({{"guard.moment_range", "N m", "the sensor's moment range, for a task with orientation: a larger |moment| "
                "faults", false, "number", "> 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.guard.moment_range); }});
  f.push_back({{"guard.stuck_force_samples", "", "identical non-zero force readings that mean a stuck sensor (0: off)",
                false, "integer", ">= 0"},
               [](Ctx& c, const YAML::Node& n) { c.integer(n, c.s.guard.stuck_force_samples); }});
  const auto joints = [&](const char* name, const char* unit, const char* what, const char* bounds,
                          JointVector GuardParams::*member) {
    f.push_back({{std::string("guard.") + name, unit, what, false, kPerJointType, bounds},
                 [member](Ctx& c, const YAML::Node& n) { c.per_joint(n, c.n, c.s.guard.*member); }});
  };
  joints("max_torque", "N m", "per-joint torque limit (default: a robot file's effort limits)", "> 0", &GuardParams::max_torque);
  joints("max_torque_rate", "N m/s", "per-joint torque-rate limit (also from zero after a reset)", "> 0",
         &GuardParams::max_torque_rate);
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
}

inline void add_fault_fields(std::vector<Field>& f) {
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
  f.push_back({{"fault.duration", "s", "how long it acts (0: one sample, or to the end for stuck, stale, dropped, jump)",
                false, "number", ">= 0"},
               [](Ctx& c, const YAML::Node& n) { c.number(n, c.s.fault.duration); }});
  f.push_back({{"fault.spike", "N", "force_spike: added to the measured force, one per task coordinate (default 2e4 each); "
                "time_jump: its first entry [s]", false, "a list of m", "finite"},
               [](Ctx& c, const YAML::Node& n) { c.task_vector(n, c.m, c.s.fault.spike); }});
}

/// Every key above, in the order the docs list them after the arm's, the task's and the start's.
inline void add_scenario_fields(std::vector<Field>& f) {
  add_tool_fields(f, "tool", &RobotScenario::tool, "true arm: ");
  add_tool_fields(f, "controller_tool", &RobotScenario::controller_tool, "controllers' belief (default: tool): ");
  add_model_scale_fields(f);
  add_impedance_fields(f);
  add_wall_and_sensor_fields(f);
  add_simulation_fields(f);
  add_loop_fields(f);
  add_guard_fields(f);
  add_fault_fields(f);
}

/// The same keys as YAML, readable back: `matrix` and `list` write a matrix and a vector; `m`
/// the task's size (the default spike's); `impedance_extra` more lines of the impedance section.
template <class MatrixText, class ListText>
std::string scenario_fields_yaml(const RobotScenario& s, int m, MatrixText matrix, ListText list,
                                 const std::string& impedance_extra) {
  const auto n = [](double v) { return format_number(v); };
  const auto flag = [](bool b) { return b ? "true" : "false"; };
  std::ostringstream os;
  const auto tool = [&](const char* section, const PayloadParams& p) {
    os << section << ":\n  mass: " << n(p.mass) << "\n  com: " << list(p.com_E) << "\n  inertia: " << matrix(p.inertia_E) << "\n";
  };
  tool("tool", s.tool);
  tool("controller_tool", s.controller_tool);
  os << "impedance:\n  mass: " << matrix(s.impedance.mass) << "\n  damping: " << matrix(s.impedance.damping)
     << "\n  stiffness: " << matrix(s.impedance.stiffness) << "\n" << impedance_extra;
  os << "wall:\n  point: " << list(s.wall.point) << "\n  normal: " << list(s.wall.normal)
     << "\n  stiffness: " << n(s.wall.stiffness) << "\n  damping: " << n(s.wall.damping)
     << "\n  friction: " << n(s.wall.friction) << "\n  friction_speed: " << n(s.wall.friction_speed) << "\n";
  os << "sensor:\n  noise_std: " << n(s.sensor.noise_std) << "\n  cutoff_hz: " << n(s.sensor.cutoff_hz)
     << "\n  delay_samples: " << s.sensor.delay_samples << "\n  seed: " << s.sensor.seed
     << "\n  wrist: " << flag(s.wrist_sensor) << "\n  offset: " << list(s.sensor_offset) << "\n";
  const SimulationSettings& sim = s.simulation;
  os << "simulation:\n  duration: " << n(sim.duration) << "\n  plant_step: " << n(sim.plant_step)
     << "\n  control_period: " << n(sim.control_period) << "\n  computation_delay: " << sim.computation_delay
     << "\n  divergence_speed: " << n(sim.divergence_speed) << "\n  max_model_error: " << n(sim.max_model_error)
     << "\n  max_model_orientation_error: " << n(sim.max_model_orientation_error)
     << "\n  max_plant_steps: " << n(sim.max_plant_steps) << "\n  max_memory_mb: " << n(sim.max_memory_mb) << "\n";
  const auto loop = [&](const char* section, const InnerLoopParams& l) {
    os << section << ":\n  p_gain: " << matrix(l.p_gain) << "\n  d_gain: " << matrix(l.d_gain)
       << "\n  acceleration_feedforward: " << flag(l.acceleration_feedforward) << "\n";
  };
  loop("pb", s.pb_loop);
  os << "  model_integration: " << scheme_key(s.pb_scheme) << "\n";
  loop("im", s.im_loop);
  os << "  integration_step: " << n(s.im_step) << "\n  predictor: " << scheme_key(s.im_scheme) << "\n";
  const JacobianDamping& j = s.jacobian_damping;
  os << "controllers:\n  singular_region: " << n(j.singular_region) << "\n  max_damping: " << n(j.max_damping)
     << "\n  singular_region_rotation: " << n(j.singular_region_rotation)
     << "\n  max_damping_rotation: " << n(j.max_damping_rotation) << "\n";
  const GuardParams& g = s.guard;
  os << "guard:\n  enabled: " << flag(s.guard_enabled) << "\n  period_tolerance: " << n(g.period_tolerance)
     << "\n  max_missed_cycles: " << g.max_missed_cycles << "\n  max_measurement_age: " << n(g.max_measurement_age)
     << "\n  force_range: " << n(g.force_range) << "\n  moment_range: " << n(g.moment_range)
     << "\n  stuck_force_samples: " << g.stuck_force_samples << "\n  max_torque: " << list(g.max_torque)
     << "\n  max_torque_rate: " << list(g.max_torque_rate) << "\n  max_reference_rate: " << list(g.max_reference_rate)
     << "\n  hold_damping: " << list(g.hold_damping)
     << "\n  hold: " << (g.hold_mode == HoldMode::kDamping ? "damping" : "reference")
     << "\n  hold_stiffness: " << list(g.hold_stiffness) << "\n  joint_min: " << list(g.joint_min)
     << "\n  joint_max: " << list(g.joint_max) << "\n";
  os << "fault:\n  kind: " << sensor_fault_key(s.fault.kind) << "\n  time: " << n(s.fault.time)
     << "\n  duration: " << n(s.fault.duration) << "\n  spike: " << list(s.fault.spike_for(m)) << "\n";
  return os.str();
}

}  // namespace impctl::yaml::detail
