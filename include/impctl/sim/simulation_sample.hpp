#pragma once
// One control instant of a closed-loop simulation (simulation.hpp): the robot, the ideal
// reference, the virtual trajectory, the forces and what the controller did.

#include <Eigen/Core>

#include "impctl/control/controller.hpp"

namespace impctl {

template <int Nq, int Nx>
struct SimulationSample {
  double t = 0.0;
  Eigen::Matrix<double, Nq, 1> q, qdot;
  Eigen::Matrix<double, Nx, 1> x, xdot;          ///< the robot's end effector
  Eigen::Matrix<double, Nx, 1> x_model, xdot_model;  ///< the ideal reference
  Eigen::Matrix<double, Nx, 1> x0;               ///< the virtual trajectory
  Eigen::Matrix<double, Nx, 1> force;            ///< true F_int [N]
  Eigen::Matrix<double, Nx, 1> force_model;      ///< the ideal reference's F_int [N]
  Eigen::Matrix<double, Nx, 1> force_measured;   ///< as the controller saw it (after any injected fault) [N]
  Eigen::Matrix<double, Nq, 1> tau;              ///< applied torque [N m]
  Eigen::Matrix<double, Nx, 1> reference;        ///< the controller's task reference (NaN for DB-IC)
  Eigen::Matrix<double, Nq, 1> q_d;              ///< its joint reference, as output (NaN for DB-IC)
  bool in_contact = false;        ///< the robot's end effector penetrates the wall
  bool model_in_contact = false;  ///< the ideal reference penetrates the wall
  bool x0_inside = false;         ///< the virtual trajectory is inside the wall
  bool fault_injected = false;  ///< an injected measurement fault acted on this sample
  bool controller_called = true;  ///< false while cycles are dropped (the last torque is held)
  GuardDiagnostics guard;         ///< what a GuardedController did (default for a bare one)
  JacobianConditioning jacobian;  ///< of the Jacobian the controller inverted
};

}  // namespace impctl
