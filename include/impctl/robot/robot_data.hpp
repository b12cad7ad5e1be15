#pragma once
// The terms of a robot's equations at one state (q, qdot), filled by RobotModel::compute.
//
// Model/Data split (as Pinocchio and MuJoCo): a RobotModel is constant and may be shared by any
// number of threads; each user of it (a controller, a plant, a thread of a sweep) owns a
// RobotData, made once by RobotModel::make_data() and sized there for the model's n joints.
//
// Frames and names (docs/robots.md): W is the world (the robot's fixed base frame), E the end
// effector (the URDF's tip link, the MJCF's site). X_WE is E's pose in W; p_WE its origin and
// R_WE its rotation. V_WE = [v; w] is E's spatial velocity at E's origin, both parts expressed in
// W ("world aligned"); J_WE maps qdot to it. Eq. 1 of the paper in these terms:
//
//   H(q) qddot + h(q, qdot) = tau - J_WE^T F_int_W
//   A_WE = J_WE qddot + Jdot_qdot_WE     (A_WE = [d/dt v; d/dt w], the classical acceleration)
//
// with F_int_W the wrench the end effector exerts on the environment, at E's origin, in W.

#include <Eigen/Geometry>
#include <memory>
#include <stdexcept>
#include <string>

#include "impctl/robot/joint_space.hpp"

namespace impctl {

/// An adapter's own scratch state for one RobotData (a KDL solver's buffers, an mjData). Made by
/// the model with the data; the core never looks inside.
class RobotWorkspace {
 public:
  virtual ~RobotWorkspace() = default;
};

struct RobotData {
  /// Sized for `joints` (1 to kMaxJoints; beyond, std::invalid_argument). Made by a model's
  /// make_data(), whose scratch it may hold: a RobotData must not outlive its model.
  explicit RobotData(int joints)
      : n(checked(joints)),
        q(JointVector::Zero(joints)),
        qdot(JointVector::Zero(joints)),
        J_WE(SpatialJacobian::Zero(6, joints)),
        H(JointMatrix::Zero(joints, joints)),
        h(JointVector::Zero(joints)) {}

  int n;                 ///< joints
  JointVector q;         ///< the state of the last compute() [rad or m]
  JointVector qdot;      ///< [rad/s or m/s]
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();  ///< E's pose in W [m]
  SpatialVector V_WE = SpatialVector::Zero();              ///< [v (m/s); w (rad/s)] of E, in W
  SpatialJacobian J_WE;                                    ///< V_WE = J_WE qdot
  SpatialVector Jdot_qdot_WE = SpatialVector::Zero();      ///< d/dt(J_WE) qdot [m/s^2; rad/s^2]
  JointMatrix H;         ///< joint-space inertia, symmetric positive definite [kg m^2, kg m, kg]
  JointVector h;         ///< Coriolis, centrifugal and gravity torques [N m or N]
  bool dynamics_valid = false;  ///< H, h, V_WE and Jdot_qdot_WE are for q, qdot (compute, not compute_kinematics)

  std::unique_ptr<RobotWorkspace> workspace;  ///< the model's scratch; null for analytic models

 private:
  static int checked(int joints) {
    if (joints < 1 || joints > kMaxJoints) {
      throw std::invalid_argument("RobotData: " + std::to_string(joints) + " joints; impctl takes 1 to " +
                                  std::to_string(kMaxJoints) + " (kMaxJoints)");
    }
    return joints;
  }
};

}  // namespace impctl
