#pragma once
// One control instant of a closed-loop simulation (simulation.hpp): the robot, the ideal
// reference, the virtual trajectory, the forces and what the controller did. Joint vectors have
// the robot's n entries, task vectors the task's m (its axes, in W).

#include "impctl/control/controller_io.hpp"

namespace impctl {

struct SimulationSample {
  double t = 0.0;                ///< [s]
  JointVector q, qdot;           ///< [rad, rad/s]
  TaskVector x, xdot;            ///< the robot's end effector [m, m/s]
  TaskVector x_ideal, xdot_ideal;  ///< the ideal impedance [m, m/s]
  TaskVector x0;                 ///< the virtual trajectory [m]
  TaskVector force;              ///< true F_int [N]
  TaskVector force_ideal;        ///< the ideal impedance's F_int [N]
  TaskVector force_measured;     ///< as the controller saw it (after any injected fault) [N]
  JointVector tau;               ///< applied torque [N m]
  TaskVector reference;          ///< the controller's task reference (NaN for DB-IC) [m]
  JointVector q_d;               ///< its joint reference, as output (NaN for DB-IC) [rad]
  bool in_contact = false;        ///< the robot's end effector penetrates the wall
  bool ideal_in_contact = false;  ///< the ideal impedance penetrates the wall
  double x0_depth = 0.0;          ///< the virtual trajectory's depth beyond the wall [m] (> 0: inside)
  bool fault_injected = false;    ///< an injected measurement fault acted on this sample
  bool controller_called = true;  ///< false while cycles are dropped (the last torque is held)
  GuardDiagnostics guard;         ///< what a GuardedController did (default for a bare one)
  JacobianConditioning jacobian;  ///< of the Jacobian the controller inverted
  int ik_iterations = 0;          ///< of the controller's IK this sample (PB-IC, IM-IC)
  IkStatus ik_status = IkStatus::kOk;

  /// the virtual trajectory is inside the wall
  bool x0_inside() const noexcept { return x0_depth > 0.0; }
};

}  // namespace impctl
