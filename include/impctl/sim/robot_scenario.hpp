#pragma once
// A contact task: the true robot and the one the controllers believe (each a RobotModel: the
// paper's two-link arm from its closed forms, a URDF or an MJCF; with a tool as a payload), a
// task of some translations or the full pose (task_axes.hpp), the desired impedance on it, the
// wall-and-slide task of Fig. 4 (wall_slide_trajectory.hpp), the gains, an optional null-space
// posture for DB-IC, the guard, an injected fault and the simulation settings. Every shipped
// scenario is one: the paper's planar task (configs/paper-2d-*.yaml: the two-link arm, axes x, y)
// and the Panda's (configs/panda-wall*.yaml: 7 joints, the full pose).

#include <memory>
#include <optional>
#include <string>

#include "impctl/control/controller.hpp"
#include "impctl/control/damped_inverse.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/null_space.hpp"
#include "impctl/control/owned_controller.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "impctl/sim/sensor_fault.hpp"
#include "impctl/sim/simulation.hpp"
#include "impctl/sim/wall_slide_trajectory.hpp"

namespace impctl {

/// How a scenario named a robot model (robot.model, robot.tip, robot.site), for the record.
struct RobotFileName {
  std::string model;  ///< a .urdf or .xml path, or paper-two-link (the closed forms)
  std::string tip;    ///< URDF tip link
  std::string site;   ///< MJCF site
};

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
  /// The start configuration, at rest, E outside the wall [rad]; with x_start, the IK's seed
  /// (unless start_elbow gives it).
  JointVector q_start;
  /// x_0(0), the task coordinates the arm starts at rest at (start.x; a task of translations
  /// only): the start configuration is solved for it (start_configuration). Empty: q_start.
  std::optional<TaskVector> x_start;
  /// A two-joint arm's elbow branch for x_start: the IK starts from q = (0, -1) rad for up,
  /// (0, 1) for down, and the sign of q2 is checked (up: q2 <= 0). Empty: q_start seeds it.
  std::optional<ElbowBranch> start_elbow;

  int joint_count() const { return robot_model ? robot_model->joint_count() : 0; }
  /// every problem, each naming its field. Precondition for the rest of this header.
  ParamErrors validate() const;

  /// The paper's nominal planar task (Sec. 5.1-5.2) on its two-link arm (Eq. 25, the closed
  /// forms), with impctl's choices for what it leaves open (docs/reproduction.md):
  /// configs/paper-2d-nominal.yaml.
  static RobotScenario paper_nominal();
};

/// The paper's arm from its closed forms (PlanarTwoLinkModel), named paper-two-link.
std::shared_ptr<const RobotModel> two_link_arm(const PlanarTwoLinkParams& params = {});

/// The scenario's arms as the paper's two-link arm: the true one with `robot`'s closed forms, the
/// controllers' with `belief`'s (robot.* and controller_model.* of paper-two-link).
void set_two_link_arms(RobotScenario& s, const PlanarTwoLinkParams& robot, const PlanarTwoLinkParams& belief);

/// The closed forms' parameters of a two-link arm made by two_link_arm; null for any other model.
const PlanarTwoLinkParams* two_link_params(const RobotModel* model);

/// The start configuration: q_start, or the IK's solution for x_start (DLS, from the elbow's seed
/// or q_start). Precondition: the scenario's models are set; x_start has the task's size.
IkResult start_configuration(const RobotScenario& s);

/// Legal but likely unstable in discrete time (impctl/sampling.hpp): the desired impedance, free
/// and against the wall, the inner loops and IM-IC's step against the control period; the arm
/// against the wall against the plant step. Precondition: validate() is empty.
ParamErrors discrete_time_warnings(const RobotScenario& s);

/// The true arm with the true tool; the controllers' arm with the believed tool.
std::shared_ptr<const RobotModel> scenario_plant(const RobotScenario& s);
std::shared_ptr<const RobotModel> scenario_belief(const RobotScenario& s);

/// The virtual trajectory from the start pose (the plant's at start_configuration; its task
/// coordinates x_start's when given).
WallSlideTrajectory scenario_trajectory(const RobotScenario& s);

/// What the scenario's controllers are made of: the belief (scenario_belief), the task, the
/// impedance, the schemes, the gains, the null space and the IK's posture, the wall-and-slide
/// x_0, and the guard when guard_enabled. Precondition: s.validate() is empty.
ControllerSpec robot_controller_spec(const RobotScenario& s);

/// The guard's parameters as run: s.guard with the simulation's control period.
GuardParams scenario_guard_params(const RobotScenario& s);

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

/// Runs any controller on the scenario's arm, wall, task, sensor and fault (a test wraps a method
/// in its own probes this way; examples/guarded_loop.cpp builds its own guard).
SimulationResult run_robot_scenario(const RobotScenario& s, const ImpedanceController& controller,
                                    const RunOptions& options = {}, const Plant* plant = nullptr);

}  // namespace impctl
