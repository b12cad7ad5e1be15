#pragma once
// The planar contact task of the paper's Sec. 5 as one value: the true arm, the arm the
// controllers believe in, the desired impedance (Eq. 26), the task of Fig. 4, the wall, the
// sensor, the gains (Eq. 27) and the simulation settings. configs/paper-2d-*.yaml are these.

#include <memory>

#include "impctl/control/controller.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"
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
  PlanarTwoLinkParams robot;             ///< the true plant
  PlanarTwoLinkParams controller_model;  ///< what every controller believes (Sec. 5.3 changes the load)
  ImpedanceParams<2> impedance;          ///< Eq. 26
  ContactTaskParams task;                ///< Fig. 4
  WallParams<2> wall;                    ///< K_e = 1e5 N/m (Sec. 5.1), 2e5 in Sec. 5.4
  ForceSensorParams sensor;
  SimulationSettings simulation;
  InnerLoopParams<2> pb_loop;            ///< Eq. 27
  IntegrationScheme pb_scheme = IntegrationScheme::kExact;  ///< PB-IC's model step over one control period
  InnerLoopParams<2> im_loop;            ///< Eq. 27
  double im_step = 0.0;                  ///< IM-IC Delta t [s]; 0: the control period
  IntegrationScheme im_scheme = IntegrationScheme::kExact;
  ElbowBranch start_elbow = ElbowBranch::kUp;  ///< the arm starts at rest at x_0(0), on this branch
  JacobianDamping jacobian_damping;      ///< every controller's J^-1 near singular poses (damped_inverse.hpp)
  /// GuardedController around the method; its control_period is simulation.control_period.
  /// Off in the paper's scenarios: the paper's controllers are unguarded.
  bool guard_enabled = false;
  GuardParams<2> guard;
  SensorFaultParams<2> fault;            ///< a measurement fault to inject (none by default)
  /// The true arm from a robot model (robot.model: a URDF through KDL, an MJCF through MuJoCo)
  /// instead of the closed forms of `robot`; null: the closed forms. Two joints; the task is x, y
  /// of its end effector (PlanarTaskView).
  std::shared_ptr<const RobotModel> robot_model;
  /// The controllers' arm from a robot model (controller_model.model); null: the closed forms of
  /// `controller_model`.
  std::shared_ptr<const RobotModel> controller_robot_model;
  RobotFileName robot_file, controller_file;

  /// The paper's nominal scenario (Sec. 5.1-5.2), with impctl's choices for what it leaves open
  /// (docs/reproduction.md).
  static PlanarScenario paper_nominal();

  ParamErrors validate() const;
};

/// Legal but likely unstable in discrete time (impctl/sampling.hpp): the desired impedance, free
/// and against the wall, the inner loops and IM-IC's step against the control period; the arm
/// against the wall against the plant step. Precondition: validate() is empty.
ParamErrors discrete_time_warnings(const PlanarScenario& scenario);

/// One method on the scenario's controller model, and its guard when scenario.guard_enabled: the
/// objects the controller refers to, owned together. Precondition: scenario.validate() is empty.
class PlanarController {
 public:
  PlanarController(const PlanarScenario& scenario, Method method);
  ~PlanarController();
  PlanarController(const PlanarController&) = delete;
  PlanarController& operator=(const PlanarController&) = delete;

  /// The method itself, unguarded.
  ImpedanceController<2, 2>& method() { return *method_; }
  /// What the robot gets: the guard around the method, or the method when the guard is off.
  ImpedanceController<2, 2>& controller() { return guard_ ? *guard_ : *method_; }

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<ImpedanceController<2, 2>> method_;
  std::unique_ptr<GuardedController<2, 2>> guard_;
};

/// The guard's parameters as run: scenario.guard with the simulation's control period.
GuardParams<2> planar_guard_params(const PlanarScenario& scenario);

/// Runs one method on the scenario. Precondition: validate() is empty.
SimulationResult<2, 2> run_planar(const PlanarScenario& scenario, Method method);

/// Runs any controller on the scenario's arm, wall, task, sensor and fault (a test wraps the
/// method in its own probes this way). Precondition: validate() is empty.
SimulationResult<2, 2> run_planar(const PlanarScenario& scenario, ImpedanceController<2, 2>& controller);

/// The start configuration: the arm at rest at x_0(0) on scenario.start_elbow (for a robot model
/// from a file: damped least squares from q = (0, -1) rad for up, (0, 1) for down, and the sign
/// of q2 checked).
IkResult<2> planar_start(const PlanarScenario& scenario);

/// The true arm as the controllers' interface sees it: the closed forms, or the robot model
/// through the task's x and y. One per user (PlanarTaskView is not shared between threads).
std::unique_ptr<FixedRobotModel<2, 2>> planar_arm(const PlanarScenario& scenario);
/// The controllers' arm likewise.
std::unique_ptr<FixedRobotModel<2, 2>> planar_belief(const PlanarScenario& scenario);

}  // namespace impctl
