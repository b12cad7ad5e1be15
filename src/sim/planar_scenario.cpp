#include "impctl/sim/planar_scenario.hpp"

#include <memory>

#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/scaled_dynamics.hpp"
#include "impctl/sampling.hpp"

#include "impctl/control/make_method.hpp"
#include "scenario_common.hpp"

namespace impctl {

PlanarScenario PlanarScenario::paper_nominal() {
  PlanarScenario s;
  // Eq. 26
  s.impedance.mass = Eigen::Matrix2d(Eigen::Vector2d(100.0, 100.0).asDiagonal());
  s.impedance.damping = Eigen::Matrix2d(Eigen::Vector2d(3500.0, 3500.0).asDiagonal());
  s.impedance.stiffness = Eigen::Matrix2d(Eigen::Vector2d(62500.0, 62500.0).asDiagonal());
  // Sec. 5.1: K_e = 1e5 N/m; a vertical wall at x = 0.5 m, its normal along +x
  s.wall.point = Eigen::Vector3d(0.5, 0.0, 0.0);
  s.wall.normal = Eigen::Vector3d::UnitX();
  s.wall.stiffness = 1e5;
  // Eq. 27
  s.pb_loop.p_gain = Eigen::Matrix2d(Eigen::Vector2d(150.0, 170.0).asDiagonal());
  s.pb_loop.d_gain = Eigen::Matrix2d(Eigen::Vector2d(18.0, 10.0).asDiagonal());
  s.im_loop.p_gain = Eigen::Matrix2d(Eigen::Vector2d(0.5, 0.5).asDiagonal());
  s.im_loop.d_gain = Eigen::Matrix2d(Eigen::Vector2d(0.1, 0.1).asDiagonal());
  s.controller_model = s.robot;
  return s;
}

ParamErrors PlanarScenario::validate() const {
  ParamErrors errors;
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  add(robot.validate("robot."));
  add(controller_model.validate("controller_model."));
  add(impedance.validate("impedance.", kTaskSize));
  add(task.validate("task."));
  detail::validate_shared(*this, kJoints, kTaskSize, errors);
  ParamChecker check(errors);
  const auto two_joints = [&](const std::shared_ptr<const RobotModel>& m, const RobotFileName& name, const char* field) {
    if (m && m->joint_count() != 2) {
      check.fail(field, name.model,
                 "has " + std::to_string(m->joint_count()) +
                     " joints; the planar task (x and y of the end effector) needs an arm of 2");
    }
  };
  two_joints(robot_model, robot_file, "robot.model");
  two_joints(controller_robot_model, controller_file, "controller_model.model");
  if (errors.empty()) {
    const IkResult start = planar_start(*this);
    if (start.status != IkStatus::kOk) {
      check.fail("task", "start (" + format_number(task.x_outside) + ", " + format_number(task.y_low) + ")",
                 "x_0(0) must be reachable by the arm (|x| in [|l1 - l2|, l1 + l2])");
    }
  }
  return errors;
}

ParamErrors discrete_time_warnings(const PlanarScenario& s) {
  ParamErrors w;
  const double dt = s.simulation.control_period;
  const Eigen::Matrix2d m = s.impedance.mass;
  const Eigen::Matrix2d k = s.impedance.stiffness;
  // the wall's stiffness in the task's coordinates: K_e S n n^T S^T
  const Eigen::Vector2d n_task = s.wall.normal.head<2>();
  const Eigen::Matrix2d wall_k = s.wall.stiffness * n_task * n_task.transpose();
  const double omega_m = max_natural_frequency<2>(m, k);
  warn_omega_step(w, "impedance.stiffness", s.impedance.stiffness.maxCoeff(), omega_m, dt, "the desired impedance",
                  "simulation.control_period");
  warn_omega_step(w, "wall.stiffness", s.wall.stiffness, max_natural_frequency<2>(m, Eigen::Matrix2d(k + wall_k)), dt,
                  "the desired impedance against the wall", "simulation.control_period");
  const auto loop = [&](const std::string& name, const InnerLoopParams& l) {
    // per unit inertia: qddot = P (q_d - q) + D (qdot_d - qdot)
    const Eigen::Matrix2d p_sym = 0.5 * (l.p_gain + l.p_gain.transpose());
    warn_omega_step(w, name + ".p_gain", l.p_gain.maxCoeff(), max_natural_frequency<2>(Eigen::Matrix2d::Identity(), p_sym),
                    dt, "the inner position loop", "simulation.control_period");
  };
  loop("pb", s.pb_loop);
  loop("im", s.im_loop);
  if (s.im_step > 0.0 && s.im_step != dt) {
    warn_omega_step(w, "im.integration_step", s.im_step, omega_m, s.im_step, "the desired impedance",
                    "im.integration_step");
  }
  // the true arm against the wall, integrated at the plant step: its effective mass along the
  // wall normal at the start pose, m_n = 1 / (n^T J H^-1 J^T n)
  const std::shared_ptr<const RobotModel> arm = planar_arm(s);
  const IkResult start = planar_start(s);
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

IkResult planar_start(const PlanarScenario& s) {
  TaskVector x0, xd0;
  ContactTaskTrajectory(s.task).sample(0.0, x0, xd0);
  const std::shared_ptr<const RobotModel> arm = planar_arm(s);
  RobotData scratch = arm->make_data();
  const bool up = s.start_elbow == ElbowBranch::kUp;
  IkResult r = inverse_kinematics_dls(*arm, PlanarScenario::task_axes(), x0, Eigen::Vector2d(0.0, up ? -1.0 : 1.0),
                                      DlsSettings{}, scratch);
  // the branch asked for: q2 <= 0 is up, as for the closed forms
  if (r.status == IkStatus::kOk && (up ? r.q(1) > 0.0 : r.q(1) < 0.0)) r.status = IkStatus::kNotConverged;
  return r;
}

std::shared_ptr<const RobotModel> planar_arm(const PlanarScenario& s) {
  std::shared_ptr<const RobotModel> arm = s.robot_model;
  if (!arm) arm = std::make_shared<const PlanarTwoLinkModel>(s.robot);
  return with_payload(std::move(arm), s.tool);
}

std::shared_ptr<const RobotModel> planar_belief(const PlanarScenario& s) {
  std::shared_ptr<const RobotModel> arm = s.controller_robot_model;
  if (!arm) arm = std::make_shared<const PlanarTwoLinkModel>(s.controller_model);
  arm = with_payload(std::move(arm), s.controller_tool);
  return with_scaled_dynamics(std::move(arm), s.controller_mass_scale, s.controller_inertia_scale);
}

ControllerSpec planar_controller_spec(const PlanarScenario& s) {
  ControllerSpec c = detail::controller_spec_of(s);
  c.belief = planar_belief(s);
  c.axes = PlanarScenario::task_axes();
  c.trajectory = std::make_shared<const ContactTaskTrajectory>(s.task);
  if (s.guard_enabled) c.guard = planar_guard_params(s);
  return c;
}

GuardParams planar_guard_params(const PlanarScenario& s) {
  GuardParams g = s.guard;
  g.control_period = s.simulation.control_period;
  return g;
}

SimulationResult run_planar(const PlanarScenario& s, const ImpedanceController& controller, const RunOptions& options,
                            const Plant* plant) {
  const std::shared_ptr<const RobotModel> arm = planar_arm(s);
  const ContactTaskTrajectory trajectory(s.task);
  const Wall wall(s.wall);
  const BuiltinPlant builtin(*arm, s.wall, s.simulation.plant_step);
  Simulation sim(plant != nullptr ? *plant : builtin, PlanarScenario::task_axes(), wall, s.impedance, trajectory, s.sensor,
                 s.simulation, s.fault);
  if (s.wrist_sensor) sim.set_wrist_sensor(Simulation::WristSensor::at_E(s.tool, s.controller_tool, s.sensor_offset));
  return sim.run(controller, planar_start(s).q, options);
}

SimulationResult run_planar(const PlanarScenario& s, Method method, const RunOptions& options, const Plant* plant) {
  const PlanarController c(s, method);
  return run_planar(s, c.controller(), options, plant);
}

}  // namespace impctl
