#pragma once
// A contact task for any arm: the true robot and the one the controllers believe (each a
// RobotModel, from a URDF or an MJCF, with a tool as a payload), a task of translation or full
// pose (task_axes.hpp), the desired impedance on it, the wall-and-slide task of Fig. 4 in 3-D
// (wall_slide_trajectory.hpp), the gains, an optional null-space posture for DB-IC, the guard
// and the simulation settings. configs/panda-wall*.yaml are these.

#include <memory>

#include "impctl/control/controller.hpp"
#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/null_space.hpp"
#include "impctl/control/owned_controller.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/sim/planar_scenario.hpp"
#include "impctl/sim/sensor_fault.hpp"
#include "impctl/sim/simulation.hpp"
#include "impctl/sim/wall_slide_trajectory.hpp"

namespace impctl {

struct RobotScenario {
  /// the arm without its tool (plant), and as the controllers believe it (null: the same)
  std::shared_ptr<const RobotModel> robot_model;
  std::shared_ptr<const RobotModel> controller_robot_model;
  RobotFileName robot_file, controller_file;
  /// the true arm as an MJCF for the MuJoCo plant (robot.mjcf, robot.mjcf_site); empty: robot_file's
  RobotFileName mujoco_file;
  PayloadParams tool;             ///< the true tool on E
  PayloadParams controller_tool;  ///< the tool the controllers believe in
  /// Every mass and inertia of the controllers' arm and believed tool times this
  /// (scaled_dynamics.hpp). 1: as believed.
  double controller_mass_scale = 1.0;
  /// Their H and Coriolis terms only, gravity as believed: the 1-D analysis's eps_M alone. 1: none.
  double controller_inertia_scale = 1.0;
  TaskAxes axes = TaskAxes::translation();
  ImpedanceParams impedance = ImpedanceParams::identity(3);  ///< m x m
  WallSlideTaskParams task;
  WallParams wall;
  ForceSensorParams sensor;
  /// a wrist force/torque sensor at E (Simulation::WristSensor): it reads the true tool's weight
  /// and an offset; the controllers tare it at the start and compensate the believed tool
  bool wrist_sensor = false;
  SpatialVector sensor_offset = SpatialVector::Zero();  ///< [N, N m], in E
  SimulationSettings simulation;
  InnerLoopParams pb_loop;  ///< n x n
  IntegrationScheme pb_scheme = IntegrationScheme::kExact;
  InnerLoopParams im_loop;  ///< n x n
  double im_step = 0.0;     ///< IM-IC Delta t [s]; 0: the control period
  IntegrationScheme im_scheme = IntegrationScheme::kExact;
  JacobianDamping jacobian_damping;
  NullSpaceParams null_space;  ///< DB-IC's posture on a redundant arm (posture default: q_start)
  /// PB-IC's and IM-IC's Eq. 19 IK on a redundant arm: the fraction of the error to
  /// null_space.posture removed per cycle in the null space (0: none, the minimum-norm step)
  double ik_posture_gain = 0.0;
  bool guard_enabled = false;
  GuardParams guard;           ///< per joint (default: GuardParams::for_model of the arm)
  SensorFaultParams fault;     ///< a measurement fault to inject (none by default)
  JointVector q_start;         ///< at rest; E outside the wall [rad]

  int joint_count() const { return robot_model ? robot_model->joint_count() : 0; }
  /// every problem, each naming its field. Precondition for the rest of this header.
  ParamErrors validate() const;
};

/// The true arm with the true tool; the controllers' arm with the believed tool.
std::shared_ptr<const RobotModel> scenario_plant(const RobotScenario& s);
std::shared_ptr<const RobotModel> scenario_belief(const RobotScenario& s);

/// The virtual trajectory from the start pose (the plant's at q_start).
WallSlideTrajectory scenario_trajectory(const RobotScenario& s);

/// What the scenario's controllers are made of: the belief (scenario_belief), the task, the
/// impedance, the schemes, the gains, the null space and the IK's posture, the wall-and-slide
/// x_0, and the guard when guard_enabled. Precondition: s.validate() is empty.
ControllerSpec robot_controller_spec(const RobotScenario& s);

/// One method on the scenario's belief, and its guard when guard_enabled, owned together.
class RobotController final : public OwnedController {
 public:
  /// `trajectory`: the x_0 the method follows instead of the scenario's wall-and-slide task (a
  /// CommandedTrajectory; it must outlive the controller); null: the scenario's.
  RobotController(const RobotScenario& scenario, Method method, const VirtualTrajectory* trajectory = nullptr)
      : OwnedController(robot_controller_spec(scenario), method, trajectory) {}
};

/// Runs one method on the scenario (its plant, wall, task and sensor).
/// `plant`: the true arm, tool and wall as a plant of the scenario's plant step (MuJoCo's,
/// adapters/mujoco); null: the built-in plant on scenario_plant(s) and the scenario's wall.
SimulationResult run_robot_scenario(const RobotScenario& s, Method method, const RunOptions& options = {},
                                    const Plant* plant = nullptr);

}  // namespace impctl
