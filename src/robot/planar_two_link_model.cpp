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

void PlanarTwoLinkModel::do_compute_kinematics(RobotData& d) const noexcept {
  const Eigen::Vector2d q = d.q.head<2>();
  const Eigen::Vector2d x = arm_.forward_kinematics(q);
  d.X_WE.setIdentity();
  d.X_WE.translation() << x.x(), x.y(), 0.0;
  d.X_WE.linear() = Eigen::AngleAxisd(q(0) + q(1), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // rows vx, vy from the planar Jacobian; vz, wx, wy are 0; wz = q1dot + q2dot
  d.J_WE.setZero();
  d.J_WE.topRows<2>() = arm_.jacobian(q);
  d.J_WE.row(5).setOnes();
}

void PlanarTwoLinkModel::do_compute(RobotData& d) const noexcept {
  do_compute_kinematics(d);
  const Eigen::Vector2d q = d.q.head<2>();
  const Eigen::Vector2d qdot = d.qdot.head<2>();
  d.V_WE = d.J_WE * d.qdot;
  d.Jdot_qdot_WE.setZero();
  d.Jdot_qdot_WE.head<2>() = arm_.jacobian_dot_qdot(q, qdot);
  d.H = arm_.inertia(q);
  d.h = arm_.bias(q, qdot);
}

}  // namespace impctl
