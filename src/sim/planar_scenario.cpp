#include "impctl/sim/planar_scenario.hpp"

#include <memory>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"

namespace impctl {

PlanarScenario PlanarScenario::paper_nominal() {
  PlanarScenario s;
  // Eq. 26
  s.impedance.mass = Eigen::Vector2d(100.0, 100.0).asDiagonal();
  s.impedance.damping = Eigen::Vector2d(3500.0, 3500.0).asDiagonal();
  s.impedance.stiffness = Eigen::Vector2d(62500.0, 62500.0).asDiagonal();
  // Sec. 5.1: K_e = 1e5 N/m; a vertical wall at x = 0.5 m, its normal along +x
  s.wall.point = Eigen::Vector2d(0.5, 0.0);
  s.wall.normal = Eigen::Vector2d::UnitX();
  s.wall.stiffness = 1e5;
  // Eq. 27
  s.pb_loop.p_gain = Eigen::Vector2d(150.0, 170.0).asDiagonal();
  s.pb_loop.d_gain = Eigen::Vector2d(18.0, 10.0).asDiagonal();
  s.im_loop.p_gain = Eigen::Vector2d(0.5, 0.5).asDiagonal();
  s.im_loop.d_gain = Eigen::Vector2d(0.1, 0.1).asDiagonal();
  s.controller_model = s.robot;
  return s;
}

ParamErrors PlanarScenario::validate() const {
  ParamErrors errors;
  const auto add = [&](ParamErrors more) { errors.insert(errors.end(), more.begin(), more.end()); };
  add(robot.validate("robot."));
  add(controller_model.validate("controller_model."));
  add(impedance.validate("impedance."));
  add(task.validate("task."));
  add(wall.validate("wall."));
  add(sensor.validate("sensor."));
  add(simulation.validate("simulation."));
  add(pb_loop.validate("pb."));
  add(im_loop.validate("im."));
  ParamChecker check(errors);
  check.nonnegative("im.integration_step", im_step, "s");
  check.nonnegative("controllers.jacobian_damping", jacobian_damping, "m");
  if (errors.empty()) {
    const IkResult<2> start = planar_start(*this);
    if (start.status != IkStatus::kOk) {
      check.fail("task", "start (" + format_number(task.x_outside) + ", " + format_number(task.y_low) + ")",
                 "x_0(0) must be reachable by the arm (|x| in [|l1 - l2|, l1 + l2])");
    }
  }
  return errors;
}

IkResult<2> planar_start(const PlanarScenario& s) {
  const PlanarTwoLink arm(s.robot);
  Eigen::Vector2d x0, xd0;
  ContactTaskTrajectory(s.task).sample(0.0, x0, xd0);
  return arm.inverse_kinematics(x0, s.start_elbow);
}

SimulationResult<2, 2> run_planar(const PlanarScenario& s, Method method) {
  const PlanarTwoLink plant(s.robot);
  const PlanarTwoLink belief(s.controller_model);
  const ContactTaskTrajectory trajectory(s.task);
  const Wall<2> wall(s.wall);
  const double dt = s.simulation.control_period;
  const ImpedanceModel<2> pb_model(s.impedance, dt, s.pb_scheme);
  const ImpedanceModel<2> im_model(s.impedance, s.im_step > 0.0 ? s.im_step : dt, s.im_scheme);

  const PdInverseDynamicsLoop<2, 2> pb_loop(s.pb_loop);
  const PdInverseDynamicsLoop<2, 2> im_loop(s.im_loop);
  std::unique_ptr<ImpedanceController<2, 2>> controller;
  switch (method) {
    case Method::kDynamicsBased:
      controller = std::make_unique<DynamicsBasedController<2, 2>>(belief, pb_model, trajectory, s.jacobian_damping);
      break;
    case Method::kPositionBased:
      controller = std::make_unique<PositionBasedController<2, 2>>(belief, pb_model, trajectory, pb_loop, s.jacobian_damping);
      break;
    case Method::kInstantaneousModel:
      controller =
          std::make_unique<InstantaneousModelController<2, 2>>(belief, im_model, trajectory, im_loop, s.jacobian_damping);
      break;
  }
  const Simulation<2, 2> sim(plant, wall, s.impedance, trajectory, s.sensor, s.simulation);
  return sim.run(*controller, planar_start(s).q);
}

}  // namespace impctl
