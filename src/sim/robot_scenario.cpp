#include "impctl/sim/robot_scenario.hpp"

#include <tuple>

#include "impctl/robot/task_space_inertia.hpp"

#include <stdexcept>

#include "impctl/control/make_method.hpp"
#include "impctl/robot/scaled_dynamics.hpp"
#include "scenario_common.hpp"

namespace impctl {

std::shared_ptr<const RobotModel> scenario_plant(const RobotScenario& s) { return with_payload(s.robot_model, s.tool); }

std::shared_ptr<const RobotModel> scenario_belief(const RobotScenario& s) {
  std::shared_ptr<const RobotModel> arm =
      with_payload(s.controller_robot_model ? s.controller_robot_model : s.robot_model, s.controller_tool);
  return with_scaled_dynamics(std::move(arm), s.controller_mass_scale, s.controller_inertia_scale);
}

WallSlideTrajectory scenario_trajectory(const RobotScenario& s) {
  const std::shared_ptr<const RobotModel> plant = scenario_plant(s);
  RobotData d = plant->make_data();
  plant->compute_kinematics(s.q_start, d);
  return WallSlideTrajectory(s.axes, d.X_WE, s.wall, s.task);
}

ParamErrors RobotScenario::validate() const {
  ParamErrors errors;
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  ParamChecker check(errors);
  if (!robot_model) {
    check.fail("robot.model", "(missing)", "required: a URDF (.urdf) or an MJCF (.xml) of the arm");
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
  detail::validate_shared(*this, n, axes.size(), errors);
  if (!(ik_posture_gain >= 0.0 && ik_posture_gain <= 1.0)) {
    check.fail("ik.posture_gain", format_number(ik_posture_gain), "must be a number in [0, 1]");
  }
  add(null_space.validate("null_space.", n));
  if (q_start.size() != n) {
    check.fail("start.q", std::to_string(q_start.size()) + " entries", "must have " + std::to_string(n) + " (one per joint)");
  } else if (!q_start.allFinite()) {
    check.fail("start.q", "(vector)", "must be finite [rad]");
  } else {
    for (int i = 0; i < n; ++i) {
      const JointInfo& j = robot_model->joints()[static_cast<std::size_t>(i)];
      if (q_start(i) < j.position_min || q_start(i) > j.position_max) {
        check.fail("start.q[" + std::to_string(i) + "]", format_number(q_start(i)),
                   "must be within joint " + j.name + "'s range [" + format_number(j.position_min) + ", " +
                       format_number(j.position_max) + "]");
      }
    }
  }
  // H invertible at the start, for the true arm and the believed one: a joint that moves no mass
  // (massless links, no armature) makes H singular, and the plant's qddot = H^-1 (...) nonsense
  if (errors.empty()) {
    for (const auto& [field, model, file] :
         {std::tuple{"robot.model", robot_model.get(), &robot_file}, std::tuple{"controller_model.model", controller_robot_model.get(), &controller_file}}) {
      if (model == nullptr) continue;
      RobotData d = model->make_data();
      model->compute(q_start, JointVector::Zero(n), d);
      if (const double ratio = inertia_pivot_ratio(d); !(ratio >= kMinInertiaPivotRatio)) {
        std::string at;
        for (int i = 0; i < n; ++i) at += (i ? ", " : "") + format_number(q_start(i));
        check.fail(field, file->model,
                   "has a singular joint-space inertia H at start.q = [" + at + "] (LDL^T pivot ratio " + format_number(ratio) +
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
      check.fail(what.substr(0, colon), "(the start pose)", what.substr(colon + 2));
    }
  }
  return errors;
}

ControllerSpec robot_controller_spec(const RobotScenario& s) {
  ControllerSpec c = detail::controller_spec_of(s);
  c.belief = scenario_belief(s);
  c.axes = s.axes;
  c.null_space = s.null_space;
  if (s.ik_posture_gain > 0.0) {
    c.ik.posture = s.null_space.posture;
    c.ik.posture_gain = s.ik_posture_gain;
  }
  c.trajectory = std::make_shared<const WallSlideTrajectory>(scenario_trajectory(s));
  if (s.guard_enabled) c.guard = s.guard;
  return c;
}

SimulationResult run_robot_scenario(const RobotScenario& s, Method method, const RunOptions& options,
                                    const Plant* plant) {
  const RobotController c(s, method);
  const std::shared_ptr<const RobotModel> arm = scenario_plant(s);
  const WallSlideTrajectory trajectory = scenario_trajectory(s);
  const Wall wall(s.wall);
  const BuiltinPlant builtin(*arm, s.wall, s.simulation.plant_step);
  Simulation sim(plant != nullptr ? *plant : builtin, s.axes, wall, s.impedance, trajectory, s.sensor, s.simulation, s.fault);
  if (s.wrist_sensor) sim.set_wrist_sensor(Simulation::WristSensor::at_E(s.tool, s.controller_tool, s.sensor_offset));
  return sim.run(c.controller(), s.q_start, options);
}

}  // namespace impctl
