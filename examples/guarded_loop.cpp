// A control loop as it runs on a robot: the guard around PB-IC, the driver's measurement in,
// the command out, and what to do on a fault. The "driver" here is the simulated arm, with the
// force sensor failing (NaN) at t = 1 s.
//   build/release/examples/guarded_loop
#include <cstdio>

#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/sim/robot_scenario.hpp"

int main() {
  using namespace impctl;
  // what the controller believes about the arm, the desired impedance and the task
  const RobotScenario s = RobotScenario::paper_nominal();
  const RobotModel& arm = *s.robot_model;        // paper-two-link; or a URDF through impctl::kdl, an MJCF through impctl::mujoco
  const TaskAxes axes = TaskAxes::planar_xy();   // the end effector's x and y
  const WallSlideTrajectory task = scenario_trajectory(s);  // Fig. 4 from the start pose
  const double dt = 1e-3;  // the robot's control period [s]
  const ImpedanceModel impedance(s.impedance, dt, IntegrationScheme::kExact);
  const PdInverseDynamicsLoop inner(s.pb_loop);
  const PositionBasedController pb(arm, axes, impedance, task, inner);

  // the guard: limits for this arm and task (configs/guarded-nominal.yaml explains them)
  GuardParams limits(arm.joint_count());
  limits.control_period = dt;
  limits.max_torque.setConstant(250.0);
  limits.max_torque_rate.setConstant(1e5);
  limits.hold_mode = HoldMode::kReference;  // on a fault, a joint spring to the last safe reference
  if (const ParamErrors errors = limits.validate("guard.", arm.joint_count()); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.message().c_str());
    return 2;
  }
  const GuardedController controller(pb, limits);

  // the "robot": the simulated arm; its driver hands over q, qdot and F_int every period
  RobotScenario plant = s;
  plant.fault.kind = SensorFaultKind::kNanForce;  // the force sensor reads NaN at t = 1 s
  plant.fault.time = 1.0;
  plant.simulation.duration = 1.5;
  const SimulationResult run = run_robot_scenario(plant, controller);  // calls reset() once, then update() per period

  // in a real loop: data = controller.make_data() once; each period controller.update(in, data, out),
  // send out.tau (or out.q_d), and read out.guard: a fault is latched until controller.reset(in, data).
  for (const auto& x : run.samples) {
    if (x.guard.fault != Fault::kNone) {
      std::printf("t = %.3f s: fault %s; holding, |tau| = %.1f N m (limit %.0f)\n", x.t, fault_name(x.guard.fault),
                  x.tau.cwiseAbs().maxCoeff(), limits.max_torque.maxCoeff());
      break;
    }
  }
  std::printf("held %d of %zu cycles; peak |tau| %.1f N m, peak torque rate %.0f N m/s (limit %.0f)\n",
              run.metrics.held_cycles, run.samples.size(), run.metrics.peak_torque, run.metrics.peak_torque_rate,
              limits.max_torque_rate.maxCoeff());
  return 0;
}
