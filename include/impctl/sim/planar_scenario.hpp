#pragma once
// The planar contact task of the paper's Sec. 5 as one value: the true arm, the arm the
// controllers believe in, the desired impedance (Eq. 26), the task of Fig. 4, the wall, the
// sensor, the gains (Eq. 27) and the simulation settings. configs/paper-2d-*.yaml are these.

#include "impctl/control/controller.hpp"
#include "impctl/control/impedance_model.hpp"
#include "impctl/control/virtual_trajectory.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "impctl/sim/simulation.hpp"

namespace impctl {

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
  double jacobian_damping = 1e-6;        ///< lambda of J^T (J J^T + lambda^2 I)^-1 [m]

  /// The paper's nominal scenario (Sec. 5.1-5.2), with impctl's choices for what it leaves open
  /// (docs/reproduction.md).
  static PlanarScenario paper_nominal();

  ParamErrors validate() const;
};

/// Runs one method on the scenario. Precondition: validate() is empty.
SimulationResult<2, 2> run_planar(const PlanarScenario& scenario, Method method);

/// The start configuration: the arm at rest at x_0(0) on scenario.start_elbow.
IkResult<2> planar_start(const PlanarScenario& scenario);

}  // namespace impctl
