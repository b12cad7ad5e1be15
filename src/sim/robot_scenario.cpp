#include "impctl/sim/robot_scenario.hpp"

#include <stdexcept>
#include <tuple>

#include "impctl/control/make_method.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/scaled_dynamics.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/sampling.hpp"

namespace impctl {

namespace {

constexpr const char* kTwoLinkName = "paper-two-link";

// what the controllers are given of the scenario: the impedance, the control period, the schemes,
// the inner loops, the Jacobian's damping
ControllerSpec controller_spec_of(const RobotScenario& s) {
  ControllerSpec c;
  c.impedance = s.impedance;
  c.control_period = s.simulation.control_period;
  c.pb_scheme = s.pb_scheme;
  c.im_step = s.im_step;
  c.im_scheme = s.im_scheme;
  c.pb_loop = s.pb_loop;
  c.im_loop = s.im_loop;
  c.jacobian_damping = s.jacobian_damping;
  return c;
}

// the problems of the parts every arm has, each naming its key: the tools and the belief's
// scaling, the wall, the sensor, the simulation, the loops (n joints), IM-IC's step, the
// Jacobian's damping, the guard (n joints; its control_period is the simulation's, checked
// there) and the injected fault (m task coordinates)
void validate_shared(const RobotScenario& s, int n, int m, ParamErrors& errors) {
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  add(s.tool.validate("tool."));
  add(s.controller_tool.validate("controller_tool."));
  {
    ParamChecker check(errors);
    check.positive("controller_model.mass_scale", s.controller_mass_scale);
    check.positive("controller_model.inertia_scale", s.controller_inertia_scale);
  }
  add(s.wall.validate("wall."));
  add(s.sensor.validate("sensor."));
  add(s.simulation.validate("simulation."));
  add(s.pb_loop.validate("pb.", n));
  add(s.im_loop.validate("im.", n));
  {
    ParamChecker check(errors);
    check.nonnegative("im.integration_step", s.im_step, "s");
    if (!s.sensor_offset.allFinite()) check.fail("sensor.offset", "(vector)", "must be finite [N, N m]");
  }
  add(s.jacobian_damping.validate("controllers."));
  add(s.guard.validate("guard.", n));
  add(s.fault.validate("fault.", m));
}


// what the start pose's problems are, each naming its key (start.x, start.elbow, start.q)
void validate_start(const RobotScenario& s, int n, ParamErrors& errors) {
  ParamChecker check(errors);
  if (s.x_start) {
    const TaskVector& x = *s.x_start;
    if (s.axes.has_orientation()) {
      check.fail("start.x", "(vector)", "is for a task of translations only (task.axes " + s.axes.to_string() +
                                            " has rotations): give start.q");
    } else if (x.size() != s.axes.size()) {
      check.fail("start.x", std::to_string(x.size()) + " entries",
                 "must have " + std::to_string(s.axes.size()) + " (one per task axis, " + s.axes.to_string() + ")");
    } else if (!x.allFinite()) {
      check.fail("start.x", "(vector)", "must be finite [m]");
    }
  }
  if (s.start_elbow) {
    if (!s.x_start) check.fail("start.elbow", "(given)", "needs start.x (the elbow branch of the pose solved for it)");
    if (n != 2) {
      check.fail("start.elbow", s.start_elbow == ElbowBranch::kUp ? "up" : "down",
                 "is for a two-joint arm (robot.model has " + std::to_string(n) + "): give start.q as the IK's seed");
    }
    return;
  }
  if (s.q_start.size() != n) {
    check.fail("start.q", std::to_string(s.q_start.size()) + " entries",
               s.x_start ? "must have " + std::to_string(n) + " (the seed of the pose solved for start.x), or give start.elbow"
                         : "must have " + std::to_string(n) + " (one per joint)");
    return;
  }
  if (!s.q_start.allFinite()) {
    check.fail("start.q", "(vector)", "must be finite [rad]");
    return;
  }
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = s.robot_model->joints()[static_cast<std::size_t>(i)];
    if (s.q_start(i) < j.position_min || s.q_start(i) > j.position_max) {
      check.fail(joint_entry("start.q", i), format_number(s.q_start(i)),
                 "must be within joint " + j.name + "'s range [" + format_number(j.position_min) + ", " +
                     format_number(j.position_max) + "]");
    }
  }
}

}  // namespace

std::shared_ptr<const RobotModel> two_link_arm(const PlanarTwoLinkParams& params) {
  return std::make_shared<const PlanarTwoLinkModel>(params);
}

void set_two_link_arms(RobotScenario& s, const PlanarTwoLinkParams& robot, const PlanarTwoLinkParams& belief) {
  s.robot_model = two_link_arm(robot);
  s.controller_robot_model = two_link_arm(belief);
  s.robot_file = s.controller_file = RobotFileName{kTwoLinkName, "", ""};
}

const PlanarTwoLinkParams* two_link_params(const RobotModel* model) {
  const auto* arm = dynamic_cast<const PlanarTwoLinkModel*>(model);
  return arm != nullptr ? &arm->closed_form().params() : nullptr;
}

RobotScenario RobotScenario::paper_nominal() {
  RobotScenario s;
  s.robot_model = two_link_arm();
  s.controller_robot_model = s.robot_model;
  s.robot_file.model = s.controller_file.model = kTwoLinkName;
  s.axes = TaskAxes::planar_xy();
  // Eq. 26
  s.impedance = ImpedanceParams::identity(2);
  s.impedance.mass = Eigen::Matrix2d(Eigen::Vector2d(100.0, 100.0).asDiagonal());
  s.impedance.damping = Eigen::Matrix2d(Eigen::Vector2d(3500.0, 3500.0).asDiagonal());
  s.impedance.stiffness = Eigen::Matrix2d(Eigen::Vector2d(62500.0, 62500.0).asDiagonal());
  // Sec. 5.1: K_e = 1e5 N/m; a vertical wall at x = 0.5 m, its normal along +x
  s.wall.point = Eigen::Vector3d(0.5, 0.0, 0.0);
  s.wall.normal = Eigen::Vector3d::UnitX();
  s.wall.stiffness = 1e5;
  // Fig. 4 (CHOICE: its geometry and timing): from (0.45, 0) m, 5 mm into the wall and 0.2 m up
  s.task.slide_direction = Eigen::Vector3d::UnitY();
  s.task.slide_length = 0.2;
  s.task.depth = 0.005;
  s.task.period = 2.0;
  s.task.start_time = 0.1;
  s.x_start = TaskVector(Eigen::Vector2d(0.45, 0.0));
  s.start_elbow = ElbowBranch::kUp;
  // Eq. 27
  s.pb_loop = InnerLoopParams::zero(2);
  s.im_loop = InnerLoopParams::zero(2);
  s.pb_loop.p_gain = Eigen::Matrix2d(Eigen::Vector2d(150.0, 170.0).asDiagonal());
  s.pb_loop.d_gain = Eigen::Matrix2d(Eigen::Vector2d(18.0, 10.0).asDiagonal());
  s.im_loop.p_gain = Eigen::Matrix2d(Eigen::Vector2d(0.5, 0.5).asDiagonal());
  s.im_loop.d_gain = Eigen::Matrix2d(Eigen::Vector2d(0.1, 0.1).asDiagonal());
  s.guard = GuardParams::for_model(*s.robot_model);
  s.null_space.stiffness = JointVector::Zero(2);
  s.null_space.damping = JointVector::Zero(2);
  s.q_start = start_configuration(s).q;
  s.null_space.posture = s.q_start;
  return s;
}

IkResult start_configuration(const RobotScenario& s) {
  if (!s.x_start) {
    IkResult r;
    r.q = s.q_start;
    r.status = IkStatus::kOk;
    return r;
  }
  const std::shared_ptr<const RobotModel> arm = scenario_plant(s);
  RobotData scratch = arm->make_data();
  JointVector seed = s.q_start;
  if (s.start_elbow) seed = Eigen::Vector2d(0.0, *s.start_elbow == ElbowBranch::kUp ? -1.0 : 1.0);
  IkResult r = inverse_kinematics_dls(*arm, s.axes, *s.x_start, seed, DlsSettings{}, scratch);
  // the branch asked for: q2 <= 0 is up, as for the closed forms
  if (r.status == IkStatus::kOk && s.start_elbow && (*s.start_elbow == ElbowBranch::kUp ? r.q(1) > 0.0 : r.q(1) < 0.0)) {
    r.status = IkStatus::kNotConverged;
  }
  return r;
}

ParamErrors discrete_time_warnings(const RobotScenario& s) {
  ParamErrors w;
  const double dt = s.simulation.control_period;
  const int m = s.axes.size();
  const Eigen::MatrixXd mass = s.impedance.mass, k = s.impedance.stiffness;
  // the wall's stiffness in the task's coordinates: K_e S n n^T S^T
  Eigen::VectorXd n_task = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    if (s.axes.row(i) < 3) n_task(i) = s.wall.normal(s.axes.row(i));
  }
  const Eigen::MatrixXd wall_k = s.wall.stiffness * n_task * n_task.transpose();
  const double omega_m = max_natural_frequency<Eigen::Dynamic>(mass, k);
  warn_omega_step(w, "impedance.stiffness", s.impedance.stiffness.maxCoeff(), omega_m, dt, "the desired impedance",
                  "simulation.control_period");
  warn_omega_step(w, "wall.stiffness", s.wall.stiffness, max_natural_frequency<Eigen::Dynamic>(mass, Eigen::MatrixXd(k + wall_k)),
                  dt, "the desired impedance against the wall", "simulation.control_period");
  const auto loop = [&](const std::string& name, const InnerLoopParams& l) {
    // per unit inertia: qddot = P (q_d - q) + D (qdot_d - qdot)
    const Eigen::MatrixXd p_sym = 0.5 * (l.p_gain + l.p_gain.transpose());
    const Eigen::MatrixXd unit = Eigen::MatrixXd::Identity(p_sym.rows(), p_sym.cols());
    warn_omega_step(w, name + ".p_gain", l.p_gain.maxCoeff(), max_natural_frequency<Eigen::Dynamic>(unit, p_sym), dt,
                    "the inner position loop", "simulation.control_period");
  };
  loop("pb", s.pb_loop);
  loop("im", s.im_loop);
  if (s.im_step > 0.0 && s.im_step != dt) {
    warn_omega_step(w, "im.integration_step", s.im_step, omega_m, s.im_step, "the desired impedance",
                    "im.integration_step");
  }
  // the true arm against the wall, integrated at the plant step: its effective mass along the
  // wall normal at the start pose, m_n = 1 / (n^T J H^-1 J^T n)
  const std::shared_ptr<const RobotModel> arm = scenario_plant(s);
  const IkResult start = start_configuration(s);
  if (start.status == IkStatus::kOk) {
    RobotData d = arm->make_data();
    arm->compute(start.q, JointVector::Zero(arm->joint_count()), d);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints> j = d.J_WE.topRows<3>();
    const Eigen::Vector3d n = s.wall.normal.normalized();
    const double mobility = n.dot(j * d.H.ldlt().solve(JointVector(j.transpose() * n)));
    if (mobility > 0.0) {
      warn_omega_step(w, "simulation.plant_step", s.simulation.plant_step, std::sqrt(s.wall.stiffness * mobility),
                      s.simulation.plant_step, "the arm against the wall", "simulation.plant_step");
    }
  }
  return w;
}

std::shared_ptr<const RobotModel> scenario_plant(const RobotScenario& s) { return with_payload(s.robot_model, s.tool); }

std::shared_ptr<const RobotModel> scenario_belief(const RobotScenario& s) {
  std::shared_ptr<const RobotModel> arm =
      with_payload(s.controller_robot_model ? s.controller_robot_model : s.robot_model, s.controller_tool);
  return with_scaled_dynamics(std::move(arm), s.controller_mass_scale, s.controller_inertia_scale);
}

WallSlideTrajectory scenario_trajectory(const RobotScenario& s) {
  const std::shared_ptr<const RobotModel> plant = scenario_plant(s);
  RobotData d = plant->make_data();
  plant->compute_kinematics(start_configuration(s).q, d);
  Eigen::Isometry3d X_start = d.X_WE;
  // x_0(0) = start.x exactly, not the IK's solution to its tolerance
  if (s.x_start) {
    for (int i = 0; i < s.axes.size(); ++i) X_start.translation()(s.axes.row(i)) = (*s.x_start)(i);
  }
  return WallSlideTrajectory(s.axes, X_start, s.wall, s.task);
}

ParamErrors RobotScenario::validate() const {
  ParamErrors errors;
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  ParamChecker check(errors);
  if (!robot_model) {
    check.fail("robot.model", "(missing)",
               "required: a URDF (.urdf) or an MJCF (.xml) of the arm, or paper-two-link (the paper's arm, Eq. 25)");
    return errors;
  }
  const int n = robot_model->joint_count();
  // the controllers' arm is the true arm as believed: the same joints, in the same order
  if (controller_robot_model) {
    const std::string why = joint_mismatch(controller_robot_model->joints(), "controller_model.model ('" + controller_file.model + "')",
                                           robot_model->joints(), "robot.model ('" + robot_file.model + "')");
    if (!why.empty()) check.fail("controller_model.model", controller_file.model, "must be the same arm as robot.model, joint for joint: " + why);
  }
  if (const std::string why = axes.unsupported_reason(); !why.empty()) check.fail("task.axes", axes.to_string(), why);
  add(impedance.validate("impedance.", axes));
  add(task.validate("task."));
  validate_shared(*this, n, axes.size(), errors);
  if (!(ik_posture_gain >= 0.0 && ik_posture_gain <= 1.0)) {
    check.fail("ik.posture_gain", format_number(ik_posture_gain), "must be a number in [0, 1]");
  }
  add(null_space.validate("null_space.", n));
  validate_start(*this, n, errors);
  if (errors.empty() && x_start) {
    const IkResult start = start_configuration(*this);
    if (start.status != IkStatus::kOk) {
      std::string at;
      for (int i = 0; i < x_start->size(); ++i) at += (i ? ", " : "") + format_number((*x_start)(i));
      check.fail("start.x", "[" + at + "]",
                 std::string("must be reachable by the arm") + (start_elbow ? " on the elbow branch start.elbow" : "") +
                     " (IK: " + ik_status_name(start.status) + ", residual " + format_number(start.residual) + " m)");
    }
    // the configuration solved for it within the joints' ranges (the IK does not bound them)
    for (int i = 0; i < n && start.status == IkStatus::kOk; ++i) {
      const JointInfo& j = robot_model->joints()[static_cast<std::size_t>(i)];
      if (start.q(i) < j.position_min || start.q(i) > j.position_max) {
        check.fail("start.x", "(the start pose)",
                   "is reached with joint " + j.name + " at " + format_number(start.q(i)) + ", outside its range [" +
                       format_number(j.position_min) + ", " + format_number(j.position_max) +
                       "]: give start.q (a seed nearer the pose wanted), or start.x elsewhere");
        break;
      }
    }
  }
  // H invertible at the start, for the true arm and the believed one: a joint that moves no mass
  // (massless links, no armature) makes H singular, and the plant's qddot = H^-1 (...) nonsense
  if (errors.empty()) {
    const JointVector q0 = start_configuration(*this).q;
    for (const auto& [field, model, file] :
         {std::tuple{"robot.model", robot_model.get(), &robot_file}, std::tuple{"controller_model.model", controller_robot_model.get(), &controller_file}}) {
      if (model == nullptr) continue;
      RobotData d = model->make_data();
      model->compute(q0, JointVector::Zero(n), d);
      if (const double ratio = inertia_pivot_ratio(d); !(ratio >= kMinInertiaPivotRatio)) {
        std::string at;
        for (int i = 0; i < n; ++i) at += (i ? ", " : "") + format_number(q0(i));
        check.fail(field, file->model,
                   "has a singular joint-space inertia H at " + std::string(x_start ? "the start pose solved for start.x" : "start.q") + " = [" + at + "] (LDL^T pivot ratio " + format_number(ratio) +
                       "): a joint moves no mass or inertia; give its links mass and inertia, or an armature");
      }
    }
  }
  if (errors.empty()) {
    try {
      (void)scenario_trajectory(*this);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto colon = what.find(':');
      // the start pose is start.x's when it is given
      const std::string field = what.substr(0, colon);
      check.fail(field == "start.q" && x_start ? "start.x" : field, "(the start pose)", what.substr(colon + 2));
    }
  }
  return errors;
}

ControllerSpec robot_controller_spec(const RobotScenario& s) {
  ControllerSpec c = controller_spec_of(s);
  c.belief = scenario_belief(s);
  c.axes = s.axes;
  c.null_space = s.null_space;
  if (s.ik_posture_gain > 0.0) {
    c.ik.posture = s.null_space.posture;
    c.ik.posture_gain = s.ik_posture_gain;
  }
  c.trajectory = std::make_shared<const WallSlideTrajectory>(scenario_trajectory(s));
  if (s.guard_enabled) c.guard = scenario_guard_params(s);
  return c;
}

GuardParams scenario_guard_params(const RobotScenario& s) {
  GuardParams g = s.guard;
  g.control_period = s.simulation.control_period;
  return g;
}

SimulationResult run_robot_scenario(const RobotScenario& s, const ImpedanceController& controller,
                                    const RunOptions& options, const Plant* plant) {
  const std::shared_ptr<const RobotModel> arm = scenario_plant(s);
  const WallSlideTrajectory trajectory = scenario_trajectory(s);
  const Wall wall(s.wall);
  const BuiltinPlant builtin(*arm, s.wall, s.simulation.plant_step);
  Simulation sim(plant != nullptr ? *plant : builtin, s.axes, wall, s.impedance, trajectory, s.sensor, s.simulation, s.fault);
  if (s.wrist_sensor) sim.set_wrist_sensor(Simulation::WristSensor::at_E(s.tool, s.controller_tool, s.sensor_offset));
  return sim.run(controller, start_configuration(s).q, options);
}

SimulationResult run_robot_scenario(const RobotScenario& s, Method method, const RunOptions& options,
                                    const Plant* plant) {
  const RobotController c(s, method);
  return run_robot_scenario(s, c.controller(), options, plant);
}

}  // namespace impctl
