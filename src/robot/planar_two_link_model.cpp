#include "impctl/robot/planar_two_link_model.hpp"

#include <cmath>

namespace impctl {

namespace {

std::vector<JointInfo> planar_joints() {
  // the paper gives no joint limits: a scenario's guard sets them
  return {JointInfo{"joint1", JointType::kRevolute}, JointInfo{"joint2", JointType::kRevolute}};
}

std::vector<BodyInfo> planar_bodies(const PlanarTwoLinkParams& p) {
  const double m2p = p.link2_mass + p.end_mass;
  const double c2p = (p.link2_mass * p.link2_com_ratio * p.link2_length + p.end_mass * p.link2_length) / m2p;
  // link 2 carries the end load (the closed forms combine them)
  return {BodyInfo{"link1", p.link1_mass, Eigen::Vector3d(p.link1_com_ratio * p.link1_length, 0.0, 0.0)},
          BodyInfo{"link2", m2p, Eigen::Vector3d(c2p, 0.0, 0.0)}};
}

}  // namespace

PlanarTwoLinkModel::PlanarTwoLinkModel(const PlanarTwoLinkParams& params)
    : RobotModel(planar_joints(), planar_bodies(params), "base", "tip",
                 Eigen::Vector3d(params.gravity.x(), params.gravity.y(), 0.0), "analytic planar two-link (Eq. 25)"),
      arm_(params) {}

// The closed forms of PlanarTwoLink (planar_two_link.cpp), with one sine and cosine per joint
// angle and call: those of q1 + q2 from the sum formulas (equal to the closed forms' to rounding;
// three sincos calls were a sixth of a planar DB-IC update: perf, docs/performance.md).
namespace {
struct Angles {
  explicit Angles(const JointVector& q)
      : s1(std::sin(q(0))), c1(std::cos(q(0))), s2(std::sin(q(1))), c2(std::cos(q(1))),
        s12(s1 * c2 + c1 * s2), c12(c1 * c2 - s1 * s2) {}
  double s1, c1, s2, c2, s12, c12;
};

void kinematics(const PlanarTwoLinkParams& p, const Angles& a, RobotData& d) {
  const double l1 = p.link1_length, l2 = p.link2_length;
  d.X_WE.setIdentity();
  // x = l1 [cos q1, sin q1] + l2 [cos(q1+q2), sin(q1+q2)]
  d.X_WE.translation() << l1 * a.c1 + l2 * a.c12, l1 * a.s1 + l2 * a.s12, 0.0;
  d.X_WE.linear() << a.c12, -a.s12, 0.0, a.s12, a.c12, 0.0, 0.0, 0.0, 1.0;  // about z by q1 + q2
  // rows vx, vy from the planar Jacobian; vz, wx, wy are 0; wz = q1dot + q2dot
  d.J_WE.setZero();
  d.J_WE(0, 0) = -l1 * a.s1 - l2 * a.s12;
  d.J_WE(0, 1) = -l2 * a.s12;
  d.J_WE(1, 0) = l1 * a.c1 + l2 * a.c12;
  d.J_WE(1, 1) = l2 * a.c12;
  d.J_WE.row(5).setOnes();
}

// the pose, J, V and Jdot qdot
void motion(const PlanarTwoLinkParams& p, const Angles& a, RobotData& d) {
  kinematics(p, a, d);
  const Eigen::Vector2d qdot = d.qdot.head<2>();
  // V = J qdot: vx, vy and wz (the rows that are not zero)
  d.V_WE << d.J_WE(0, 0) * qdot(0) + d.J_WE(0, 1) * qdot(1), d.J_WE(1, 0) * qdot(0) + d.J_WE(1, 1) * qdot(1), 0.0,
      0.0, 0.0, qdot(0) + qdot(1);
  d.Jdot_qdot_WE.setZero();
  // d/dt J times qdot: the centripetal accelerations of the two links
  const double l1 = p.link1_length, l2 = p.link2_length;
  const double w1 = qdot(0), w12 = qdot(0) + qdot(1);
  d.Jdot_qdot_WE(0) = -l1 * a.c1 * w1 * w1 - l2 * a.c12 * w12 * w12;
  d.Jdot_qdot_WE(1) = -l1 * a.s1 * w1 * w1 - l2 * a.s12 * w12 * w12;
}

}  // namespace

void PlanarTwoLinkModel::do_compute_kinematics(RobotData& d) const noexcept {
  kinematics(arm_.params(), Angles(d.q), d);
}

void PlanarTwoLinkModel::do_compute_motion(RobotData& d) const noexcept { motion(arm_.params(), Angles(d.q), d); }

void PlanarTwoLinkModel::do_compute(RobotData& d) const noexcept {
  const Angles a(d.q);
  motion(arm_.params(), a, d);
  d.H = arm_.inertia_from(a.c2);
  d.h = arm_.bias_from(d.q.head<2>(), d.qdot.head<2>(), a.s2);
}

}  // namespace impctl
