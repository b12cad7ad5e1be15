#pragma once
// The planar two-link arm of the paper's Sec. 5.1 (Eq. 25): revolute joints, the task space
// the end-effector position (x, y) in the base frame.
//
// q1 is link 1's angle from the base x axis, q2 link 2's angle relative to link 1. The paper
// gives lengths and masses only: how the mass is distributed and whether gravity acts are
// parameters here (defaults: uniform slender links, the end load a point mass at the tip, a
// horizontal plane with no gravity; docs/reproduction.md).
//
// Dynamics (link 2 and the load combined: m2' = m2 + m_e, c2' its centre of mass, I2' its
// inertia about it):
//   H11 = I1 + m1 c1^2 + I2' + m2' (l1^2 + c2'^2 + 2 l1 c2' cos q2)
//   H12 = I2' + m2' (c2'^2 + l1 c2' cos q2),   H22 = I2' + m2' c2'^2
//   h   = [-b (2 q1dot q2dot + q2dot^2), b q1dot^2] - sum_i m_i J_ci^T g,  b = m2' l1 c2' sin q2

#include <Eigen/Core>
#include <optional>

#include "impctl/param_error.hpp"
#include "impctl/robot/inverse_kinematics.hpp"

namespace impctl {

struct PlanarTwoLinkParams {
  double link1_length = 0.40;  ///< l1 [m]
  double link2_length = 0.30;  ///< l2 [m]
  double link1_mass = 8.0;     ///< m1 [kg]
  double link2_mass = 5.0;     ///< m2 [kg]
  double end_mass = 4.0;       ///< m_end [kg], a point mass at the tip (the load)
  /// centre of mass of each link as a fraction of its length from its proximal joint (0.5: uniform)
  double link1_com_ratio = 0.5;
  double link2_com_ratio = 0.5;
  /// radius of gyration about the centre of mass as a fraction of the length (1/sqrt(12): a
  /// uniform slender rod; 0: a point mass)
  double link1_gyration_ratio = 0.28867513459481287;
  double link2_gyration_ratio = 0.28867513459481287;
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();  ///< [m/s^2] in the base frame, e.g. (0, -9.81)

  /// every problem, each naming `prefix` + field (e.g. "robot.link1_mass")
  ParamErrors validate(const std::string& prefix = "robot.") const;
};

enum class ElbowBranch { kUp, kDown };  ///< kUp: q2 <= 0 (elbow above the line base-tip for q1 > 0)

/// The closed forms at compile-time sizes; PlanarTwoLinkModel (planar_two_link_model.hpp) is
/// this arm as a RobotModel, which the controllers and the simulation take.
class PlanarTwoLink final {
 public:
  using JointVector = Eigen::Vector2d;
  using TaskVector = Eigen::Vector2d;
  using Jacobian = Eigen::Matrix2d;
  using JointMatrix = Eigen::Matrix2d;

  /// Precondition: params.validate() is empty.
  explicit PlanarTwoLink(const PlanarTwoLinkParams& params);

  const PlanarTwoLinkParams& params() const noexcept { return params_; }

  TaskVector forward_kinematics(const JointVector& q) const noexcept;
  Jacobian jacobian(const JointVector& q) const noexcept;
  TaskVector jacobian_dot_qdot(const JointVector& q, const JointVector& qdot) const noexcept;
  JointMatrix inertia(const JointVector& q) const noexcept;
  JointVector bias(const JointVector& q, const JointVector& qdot) const noexcept;
  /// the same, given cos q2 and sin q2 (a caller that has them: PlanarTwoLinkModel)
  JointMatrix inertia_from(double cos_q2) const noexcept;
  JointVector bias_from(const JointVector& q, const JointVector& qdot, double sin_q2) const noexcept;

  /// Analytic inverse kinematics on the given elbow branch. Out of reach: status kOutOfReach and
  /// q the configuration pointing at x, fully stretched or folded. Real-time safe: yes.
  IkResult inverse_kinematics(const TaskVector& x, ElbowBranch branch) const noexcept;

  /// The branch nearer to `reference` (the continuous choice for a moving target).
  IkResult inverse_kinematics_near(const TaskVector& x, const JointVector& reference) const noexcept;


  /// tau = H qddot + h: the torque that produces qddot with no contact [N m]
  JointVector inverse_dynamics(const JointVector& q, const JointVector& qdot, const JointVector& qddot) const noexcept {
    return inertia(q) * qddot + bias(q, qdot);
  }
  /// Kinetic and potential energy [J] (the potential relative to the base height).
  double kinetic_energy(const JointVector& q, const JointVector& qdot) const noexcept;
  double potential_energy(const JointVector& q) const noexcept;

 private:
  PlanarTwoLinkParams params_;
  // derived once
  double c1_;        // link 1 centre of mass [m]
  double i1_;        // link 1 inertia about its centre of mass [kg m^2]
  double m2p_;       // m2 + m_end
  double c2p_;       // centre of mass of link 2 with the load [m]
  double i2p_;       // its inertia about that point [kg m^2]
};

}  // namespace impctl
