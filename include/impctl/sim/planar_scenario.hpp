#pragma once
// The planar contact task of the paper's Sec. 5 as one value: the true arm, the arm the
// controllers believe in, the desired impedance (Eq. 26), the task of Fig. 4, the wall, the
// sensor, the gains (Eq. 27) and the simulation settings. configs/paper-2d-*.yaml are these.

#include <memory>

#include "impctl/control/controller.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/inner_loop.hpp"
#include "impctl/control/owned_controller.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/sim/sensor_fault.hpp"
#include "impctl/sim/simulation.hpp"

namespace impctl {

/// How a scenario named a robot model file (robot.model, robot.tip, robot.site), for the record.
struct RobotFileName {
  std::string model;  ///< a .urdf or .xml path; empty: the closed forms
  std::string tip;    ///< URDF tip link
  std::string site;   ///< MJCF site
};

struct PlanarScenario {
  /// The task's coordinates: x and y of p_WE (the wall's normal and the sliding direction).
  static TaskAxes task_axes() { return TaskAxes::planar_xy(); }
  static constexpr int kTaskSize = 2;
  static constexpr int kJoints = 2;  ///< the planar task's arm

  PlanarTwoLinkParams robot;             ///< the true plant
  PlanarTwoLinkParams controller_model;  ///< what every controller believes (Sec. 5.3 changes the load)
  ImpedanceParams impedance = ImpedanceParams::identity(kTaskSize);  ///< Eq. 26, 2 x 2
  ContactTaskParams task;                ///< Fig. 4
  WallParams wall;                       ///< K_e = 1e5 N/m (Sec. 5.1), 2e5 in Sec. 5.4; a plane in W
  ForceSensorParams sensor;
  PayloadParams tool;             ///< the true tool on E (none by default)
  PayloadParams controller_tool;  ///< the tool the controllers believe in
  /// a wrist force/torque sensor at E (Simulation::WristSensor): it reads the true tool's weight
  /// and an offset; the controllers tare it at the start and compensate the believed tool
  bool wrist_sensor = false;
  SpatialVector sensor_offset = SpatialVector::Zero();  ///< [N, N m], in E
  SimulationSettings simulation;
  InnerLoopParams pb_loop = InnerLoopParams::zero(kJoints);  ///< Eq. 27, n x n
  IntegrationScheme pb_scheme = IntegrationScheme::kExact;  ///< PB-IC's model step over one control period
  InnerLoopParams im_loop = InnerLoopParams::zero(kJoints);  ///< Eq. 27
  double im_step = 0.0;                  ///< IM-IC Delta t [s]; 0: the control period
  IntegrationScheme im_scheme = IntegrationScheme::kExact;
  ElbowBranch start_elbow = ElbowBranch::kUp;  ///< the arm starts at rest at x_0(0), on this branch
  JacobianDamping jacobian_damping;      ///< every controller's J^-1 near singular poses (damped_inverse.hpp)
  /// GuardedController around the method; its control_period is simulation.control_period.
  /// Off in the paper's scenarios: the paper's controllers are unguarded.
  bool guard_enabled = false;
  GuardParams guard{kJoints};           ///< per-joint limits, one per joint
  SensorFaultParams fault;               ///< a measurement fault to inject (none by default)
  /// The true arm from a robot model (robot.model: a URDF through KDL, an MJCF through MuJoCo)
  /// instead of the closed forms of `robot`; null: the closed forms. Two joints; the task is x, y
  /// of its end effector.
  std::shared_ptr<const RobotModel> robot_model;
  /// The controllers' arm from a robot model (controller_model.model); null: the closed forms of
  /// `controller_model`.
  std::shared_ptr<const RobotModel> controller_robot_model;
  RobotFileName robot_file, controller_file;
  /// Every mass and inertia of the controllers' arm times this (scaled_dynamics.hpp): their H and
  /// h are s times the arm's they would otherwise believe. 1: as believed.
  double controller_mass_scale = 1.0;
  /// Their H and Coriolis terms only, gravity as believed: the 1-D analysis's eps_M alone. 1: none.
  double controller_inertia_scale = 1.0;

  /// The paper's nominal scenario (Sec. 5.1-5.2), with impctl's choices for what it leaves open
  /// (docs/reproduction.md).
  static PlanarScenario paper_nominal();

  ParamErrors validate() const;
};

/// Legal but likely unstable in discrete time (impctl/sampling.hpp): the desired impedance, free
/// and against the wall, the inner loops and IM-IC's step against the control period; the arm
/// against the wall against the plant step. Precondition: validate() is empty.
ParamErrors discrete_time_warnings(const PlanarScenario& scenario);

/// The true arm: the robot model, or the closed forms (PlanarTwoLinkModel) of scenario.robot.
std::shared_ptr<const RobotModel> planar_arm(const PlanarScenario& scenario);
/// The controllers' arm likewise (controller_robot_model, or the closed forms of controller_model).
std::shared_ptr<const RobotModel> planar_belief(const PlanarScenario& scenario);

/// What the scenario's controllers are made of: the belief (planar_belief), the task x, y, the
/// impedance, the schemes, the gains, Fig. 4's x_0 and the guard when scenario.guard_enabled.
/// Precondition: scenario.validate() is empty.
ControllerSpec planar_controller_spec(const PlanarScenario& scenario);

/// One method on the scenario's controller model, and its guard when scenario.guard_enabled,
/// owned together (owned_controller.hpp).
class PlanarController final : public OwnedController {
 public:
  /// `trajectory`: the x_0 the method follows instead of the scenario's task (a
  /// CommandedTrajectory, commanded_trajectory.hpp; it must outlive the controller); null: the
  /// scenario's.
  PlanarController(const PlanarScenario& scenario, Method method, const VirtualTrajectory* trajectory = nullptr)
      : OwnedController(planar_controller_spec(scenario), method, trajectory) {}
};

/// The guard's parameters as run: scenario.guard with the simulation's control period.
GuardParams planar_guard_params(const PlanarScenario& scenario);

/// Runs one method on the scenario. Precondition: validate() is empty. `plant`: the true arm and
/// wall as a plant of the scenario's plant step (MuJoCo's, adapters/mujoco); null: the built-in
/// plant on planar_arm(scenario) and the scenario's wall.
SimulationResult run_planar(const PlanarScenario& scenario, Method method, const RunOptions& options = {},
                            const Plant* plant = nullptr);

/// Runs any controller on the scenario's arm, wall, task, sensor and fault (a test wraps the
/// method in its own probes this way). Precondition: validate() is empty.
SimulationResult run_planar(const PlanarScenario& scenario, const ImpedanceController& controller,
                            const RunOptions& options = {}, const Plant* plant = nullptr);

/// The start configuration: the arm at rest at x_0(0) on scenario.start_elbow, by damped least
/// squares from q = (0, -1) rad for up, (0, 1) for down, and the sign of q2 checked (up: q2 <= 0).
IkResult planar_start(const PlanarScenario& scenario);

}  // namespace impctl
