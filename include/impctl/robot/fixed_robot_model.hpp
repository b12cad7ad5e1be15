#pragma once
// What a controller needs of a robot: kinematics and dynamics, at sizes fixed at compile time.
//
// The interface the controllers, the simulation and the scenarios use today (the planar arm,
// FixedRobotModel<2, 2>, and the 1-D plant). It is being replaced by the run-time-sized
// RobotModel / RobotData of robot_model.hpp (docs/robots.md), which the URDF and MJCF models
// implement; PlanarTwoLinkModel gives the planar arm in both.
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

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace impctl {

enum class IkStatus {
  kOk,            ///< |x - L(q)| <= tolerance
  kOutOfReach,    ///< x lies outside the workspace; q is the nearest configuration found
  kNotConverged,  ///< iterations exhausted; q is the best found
};

constexpr const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::kOk: return "ok";
    case IkStatus::kOutOfReach: return "out_of_reach";
    case IkStatus::kNotConverged: return "not_converged";
  }
  return "?";
}

template <int Nq>
struct IkResult {
  Eigen::Matrix<double, Nq, 1> q;
  IkStatus status = IkStatus::kNotConverged;
  double residual = 0.0;  ///< |x - L(q)| [m]
  int iterations = 0;
};

struct DlsSettings {
  double damping = 1e-3;    ///< lambda [m]
  double tolerance = 1e-10; ///< on |x - L(q)| [m]
  int max_iterations = 100;
};

template <int Nq, int Nx>
class FixedRobotModel {
 public:
  static constexpr int kJoints = Nq;
  static constexpr int kTaskDim = Nx;
  using JointVector = Eigen::Matrix<double, Nq, 1>;
  using TaskVector = Eigen::Matrix<double, Nx, 1>;
  using Jacobian = Eigen::Matrix<double, Nx, Nq>;
  using JointMatrix = Eigen::Matrix<double, Nq, Nq>;

  virtual ~FixedRobotModel() = default;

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

  /// q with L(q) = x, near `seed` (the previous solution, for continuity). The default is damped
  /// least squares from the seed; a robot with an analytic inverse overrides it.
  virtual IkResult<Nq> inverse_kinematics(const TaskVector& x, const JointVector& seed) const noexcept {
    return inverse_kinematics_dls(x, seed, DlsSettings{});
  }

  /// Damped least squares, q_{k+1} = q_k + J^T (J J^T + lambda^2 I)^-1 (x - L(q_k)), from `seed`
  /// until |x - L(q)| <= tolerance. Real-time safe: yes (bounded iterations, fixed sizes).
  IkResult<Nq> inverse_kinematics_dls(const TaskVector& x, const JointVector& seed, const DlsSettings& s) const noexcept {
    const FixedRobotModel& robot = *this;
    IkResult<Nq> r;
    r.q = seed;
    Eigen::Matrix<double, Nx, 1> error = x - robot.forward_kinematics(r.q);
    double previous = error.norm();
    int stalled = 0;
    for (r.iterations = 0; r.iterations < s.max_iterations; ++r.iterations) {
      r.residual = error.norm();
      if (r.residual <= s.tolerance) {
        r.status = IkStatus::kOk;
        return r;
      }
      const Eigen::Matrix<double, Nx, Nq> j = robot.jacobian(r.q);
      const Eigen::Matrix<double, Nx, Nx> jjt =
          j * j.transpose() + s.damping * s.damping * Eigen::Matrix<double, Nx, Nx>::Identity();
      r.q += j.transpose() * jjt.ldlt().solve(error);
      error = x - robot.forward_kinematics(r.q);
      // a residual that stops shrinking while far from zero: the target is out of reach
      stalled = error.norm() > 0.999 * previous ? stalled + 1 : 0;
      previous = error.norm();
      if (stalled >= 5 && previous > 1e3 * s.tolerance) {
        r.residual = previous;
        r.status = IkStatus::kOutOfReach;
        return r;
      }
    }
    r.residual = error.norm();
    r.status = r.residual <= s.tolerance ? IkStatus::kOk : IkStatus::kNotConverged;
    return r;
  }

  /// tau = H qddot + h: the torque that produces qddot with no contact
  JointVector inverse_dynamics(const JointVector& q, const JointVector& qdot, const JointVector& qddot) const noexcept {
    return inertia(q) * qddot + bias(q, qdot);
  }
};

}  // namespace impctl
