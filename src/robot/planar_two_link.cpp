#include "impctl/robot/planar_two_link.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace impctl {

ParamErrors PlanarTwoLinkParams::validate(const std::string& prefix) const {
  ParamErrors errors;
  ParamChecker check(errors);
  check.positive(prefix + "link1_length", link1_length, "m");
  check.positive(prefix + "link2_length", link2_length, "m");
  check.positive(prefix + "link1_mass", link1_mass, "kg");
  check.positive(prefix + "link2_mass", link2_mass, "kg");
  check.nonnegative(prefix + "end_mass", end_mass, "kg");
  for (const auto& [name, ratio] : {std::pair{"link1_com_ratio", link1_com_ratio}, std::pair{"link2_com_ratio", link2_com_ratio}}) {
    if (!(std::isfinite(ratio) && ratio >= 0.0 && ratio <= 1.0)) {
      check.fail(prefix + name, format_number(ratio), "must be a number in [0, 1]");
    }
  }
  check.nonnegative(prefix + "link1_gyration_ratio", link1_gyration_ratio);
  check.nonnegative(prefix + "link2_gyration_ratio", link2_gyration_ratio);
  check.finite(prefix + "gravity", gravity.x(), "m/s^2");
  check.finite(prefix + "gravity", gravity.y(), "m/s^2");
  return errors;
}

PlanarTwoLink::PlanarTwoLink(const PlanarTwoLinkParams& p) : params_(p) {
  const double l1 = p.link1_length;
  const double l2 = p.link2_length;
  c1_ = p.link1_com_ratio * l1;
  i1_ = p.link1_mass * std::pow(p.link1_gyration_ratio * l1, 2);
  // link 2 and the end load as one body
  const double c2 = p.link2_com_ratio * l2;
  const double i2 = p.link2_mass * std::pow(p.link2_gyration_ratio * l2, 2);
  m2p_ = p.link2_mass + p.end_mass;
  c2p_ = (p.link2_mass * c2 + p.end_mass * l2) / m2p_;
  i2p_ = i2 + p.link2_mass * std::pow(c2 - c2p_, 2) + p.end_mass * std::pow(l2 - c2p_, 2);
}

PlanarTwoLink::TaskVector PlanarTwoLink::forward_kinematics(const JointVector& q) const noexcept {
  const double l1 = params_.link1_length, l2 = params_.link2_length;
  // x = l1 [cos q1, sin q1] + l2 [cos(q1+q2), sin(q1+q2)]
  return {l1 * std::cos(q(0)) + l2 * std::cos(q(0) + q(1)), l1 * std::sin(q(0)) + l2 * std::sin(q(0) + q(1))};
}

PlanarTwoLink::Jacobian PlanarTwoLink::jacobian(const JointVector& q) const noexcept {
  const double l1 = params_.link1_length, l2 = params_.link2_length;
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  Jacobian j;
  j << -l1 * s1 - l2 * s12, -l2 * s12,  //
      l1 * c1 + l2 * c12, l2 * c12;
  return j;
}

PlanarTwoLink::TaskVector PlanarTwoLink::jacobian_dot_qdot(const JointVector& q, const JointVector& qdot) const noexcept {
  const double l1 = params_.link1_length, l2 = params_.link2_length;
  const double w1 = qdot(0), w12 = qdot(0) + qdot(1);
  // d/dt J times qdot: the centripetal accelerations of the two links
  return {-l1 * std::cos(q(0)) * w1 * w1 - l2 * std::cos(q(0) + q(1)) * w12 * w12,
          -l1 * std::sin(q(0)) * w1 * w1 - l2 * std::sin(q(0) + q(1)) * w12 * w12};
}

PlanarTwoLink::JointMatrix PlanarTwoLink::inertia(const JointVector& q) const noexcept {
  return inertia_from(std::cos(q(1)));
}

PlanarTwoLink::JointMatrix PlanarTwoLink::inertia_from(double cq2) const noexcept {
  const double l1 = params_.link1_length;
  const double h22 = i2p_ + m2p_ * c2p_ * c2p_;
  const double h12 = h22 + m2p_ * l1 * c2p_ * cq2;
  const double h11 = i1_ + params_.link1_mass * c1_ * c1_ + h22 + m2p_ * (l1 * l1 + 2.0 * l1 * c2p_ * cq2);
  JointMatrix h;
  h << h11, h12, h12, h22;
  return h;
}

PlanarTwoLink::JointVector PlanarTwoLink::bias(const JointVector& q, const JointVector& qdot) const noexcept {
  return bias_from(q, qdot, std::sin(q(1)));
}

PlanarTwoLink::JointVector PlanarTwoLink::bias_from(const JointVector& q, const JointVector& qdot,
                                                    double sq2) const noexcept {
  const double l1 = params_.link1_length;
  const double b = m2p_ * l1 * c2p_ * sq2;
  // Coriolis and centrifugal
  JointVector h{-b * (2.0 * qdot(0) * qdot(1) + qdot(1) * qdot(1)), b * qdot(0) * qdot(0)};
  // gravity: -sum_i m_i J_ci^T g
  const Eigen::Vector2d& g = params_.gravity;
  if (g.x() != 0.0 || g.y() != 0.0) {
    const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
    const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
    Eigen::Matrix2d jc1;
    jc1 << -c1_ * s1, 0.0, c1_ * c1, 0.0;
    Eigen::Matrix2d jc2;
    jc2 << -l1 * s1 - c2p_ * s12, -c2p_ * s12, l1 * c1 + c2p_ * c12, c2p_ * c12;
    h -= (params_.link1_mass * jc1.transpose() + m2p_ * jc2.transpose()) * g;
  }
  return h;
}

IkResult PlanarTwoLink::inverse_kinematics(const TaskVector& x, ElbowBranch branch) const noexcept {
  const double l1 = params_.link1_length, l2 = params_.link2_length;
  IkResult r;
  r.iterations = 0;
  // law of cosines: |x|^2 = l1^2 + l2^2 + 2 l1 l2 cos q2
  const double c2 = (x.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!std::isfinite(c2)) {
    r.q = JointVector::Zero();
    r.status = IkStatus::kOutOfReach;
    r.residual = std::numeric_limits<double>::infinity();
    return r;
  }
  const double c2_clamped = std::clamp(c2, -1.0, 1.0);
  const double s2 = (branch == ElbowBranch::kDown ? 1.0 : -1.0) * std::sqrt(1.0 - c2_clamped * c2_clamped);
  const double q2 = std::atan2(s2, c2_clamped);
  const double q1 = std::atan2(x.y(), x.x()) - std::atan2(l2 * s2, l1 + l2 * c2_clamped);
  r.q = JointVector(q1, q2);
  r.residual = (forward_kinematics(JointVector(q1, q2)) - x).norm();
  r.status = (c2 > 1.0 || c2 < -1.0) ? IkStatus::kOutOfReach : IkStatus::kOk;
  return r;
}

IkResult PlanarTwoLink::inverse_kinematics_near(const TaskVector& x, const JointVector& reference) const noexcept {
  IkResult up = inverse_kinematics(x, ElbowBranch::kUp);
  IkResult down = inverse_kinematics(x, ElbowBranch::kDown);
  // compare joint angles modulo 2 pi
  auto distance = [&](const JointVector& q) {
    JointVector d = q - reference;
    for (int i = 0; i < 2; ++i) d(i) = std::remainder(d(i), 2.0 * std::numbers::pi);
    return d.norm();
  };
  IkResult best = distance(up.q) <= distance(down.q) ? up : down;
  // unwrap onto the reference's revolution so that q moves continuously
  for (int i = 0; i < 2; ++i) best.q(i) = reference(i) + std::remainder(best.q(i) - reference(i), 2.0 * std::numbers::pi);
  return best;
}

double PlanarTwoLink::kinetic_energy(const JointVector& q, const JointVector& qdot) const noexcept {
  return 0.5 * qdot.dot(inertia(q) * qdot);
}

double PlanarTwoLink::potential_energy(const JointVector& q) const noexcept {
  const double l1 = params_.link1_length;
  const Eigen::Vector2d p1 = c1_ * Eigen::Vector2d(std::cos(q(0)), std::sin(q(0)));
  const Eigen::Vector2d p2 = l1 * Eigen::Vector2d(std::cos(q(0)), std::sin(q(0))) +
                             c2p_ * Eigen::Vector2d(std::cos(q(0) + q(1)), std::sin(q(0) + q(1)));
  // V = -sum m_i g . p_ci
  return -(params_.link1_mass * params_.gravity.dot(p1) + m2p_ * params_.gravity.dot(p2));
}

}  // namespace impctl
