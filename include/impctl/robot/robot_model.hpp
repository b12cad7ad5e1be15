#pragma once
// What a controller needs of a robot: kinematics and dynamics, at fixed sizes.
//
//   x = L(q)                 forward kinematics, task-space position        (Nx x 1)
//   xdot = J(q) qdot         J: task Jacobian                               (Nx x Nq)
//   xddot = J qddot + Jdot qdot
//   H(q) qddot + h(q, qdot) = tau - J^T F_int                                (Eq. 1, F_int on the environment)
//
// H is the joint-space inertia (Nq x Nq, symmetric positive definite); h collects Coriolis,
// centrifugal, gravity and friction torques (Nq x 1). Every method is const, allocation-free and
// noexcept: a model is shared read-only by controllers and plants (real-time safe: yes).
//
// The task space here is Euclidean (a position, Nx <= 3, or any set of coordinates that add);
// orientation in 6-D is a later extension of this interface.

#include <Eigen/Core>

namespace impctl {

template <int Nq, int Nx>
class RobotModel {
 public:
  static constexpr int kJoints = Nq;
  static constexpr int kTaskDim = Nx;
  using JointVector = Eigen::Matrix<double, Nq, 1>;
  using TaskVector = Eigen::Matrix<double, Nx, 1>;
  using Jacobian = Eigen::Matrix<double, Nx, Nq>;
  using JointMatrix = Eigen::Matrix<double, Nq, Nq>;

  virtual ~RobotModel() = default;

  /// x = L(q) [m]
  virtual TaskVector forward_kinematics(const JointVector& q) const noexcept = 0;
  /// J(q): xdot = J qdot
  virtual Jacobian jacobian(const JointVector& q) const noexcept = 0;
  /// Jdot(q, qdot) qdot [m/s^2]
  virtual TaskVector jacobian_dot_qdot(const JointVector& q, const JointVector& qdot) const noexcept = 0;
  /// H(q) [kg m^2]
  virtual JointMatrix inertia(const JointVector& q) const noexcept = 0;
  /// h(q, qdot) [N m]: everything but H qddot on the left of Eq. 1
  virtual JointVector bias(const JointVector& q, const JointVector& qdot) const noexcept = 0;

  /// tau = H qddot + h: the torque that produces qddot with no contact
  JointVector inverse_dynamics(const JointVector& q, const JointVector& qdot, const JointVector& qddot) const noexcept {
    return inertia(q) * qddot + bias(q, qdot);
  }
};

}  // namespace impctl
