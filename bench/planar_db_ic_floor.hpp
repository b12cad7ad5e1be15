#pragma once
// The floor impctl's DB-IC is measured against (issue 14): the same law on the paper's planar
// two-link arm written the way one would for that arm alone: fixed 2 x 2 sizes, no virtual calls,
// no run-time task selection, no damping of the inverse, and one sine and cosine per joint angle
// (those of q1 + q2 from the sum formulas). The law is DB-IC's (Eq. 3, db_ic.hpp):
//
//   xddot* = M^-1 {K (x_0 - x) + B (xdot_0 - J qdot) - F_int}
//   tau    = J^T F_int + h + H J^-1 (xddot* - Jdot qdot)
//
// with x_0 held (a constant virtual trajectory) and no gravity (the paper's horizontal plane).
// tests/test_bench_floor.cpp checks that it gives impctl's torque on the recorded inputs of a
// closed-loop run, so that the benchmark compares the same arithmetic.

#include <Eigen/Core>
#include <cmath>

#include "impctl/robot/planar_two_link.hpp"

namespace impctl::bench {

class PlanarDbIcFloor {
 public:
  /// M, B, K: the desired impedance [kg, N s/m, N/m]; x_0 [m]
  PlanarDbIcFloor(const PlanarTwoLinkParams& p, const Eigen::Matrix2d& mass, const Eigen::Matrix2d& damping,
                  const Eigen::Matrix2d& stiffness, const Eigen::Vector2d& x0)
      : l1_(p.link1_length), l2_(p.link2_length), x0_(x0) {
    // the closed forms' constants (planar_two_link.hpp): link 2 and the end load as one body
    const double c1 = p.link1_com_ratio * l1_;
    const double i1 = p.link1_mass * std::pow(p.link1_gyration_ratio * l1_, 2);
    const double c2 = p.link2_com_ratio * l2_;
    const double i2 = p.link2_mass * std::pow(p.link2_gyration_ratio * l2_, 2);
    const double m2p = p.link2_mass + p.end_mass;
    const double c2p = (p.link2_mass * c2 + p.end_mass * l2_) / m2p;
    const double i2p = i2 + p.link2_mass * std::pow(c2 - c2p, 2) + p.end_mass * std::pow(l2_ - c2p, 2);
    h22_ = i2p + m2p * c2p * c2p;
    h11_const_ = i1 + p.link1_mass * c1 * c1 + h22_ + m2p * l1_ * l1_;
    b_ = m2p * l1_ * c2p;
    const Eigen::Matrix2d m_inv = mass.inverse();
    m_inv_ = m_inv;
    m_inv_k_ = m_inv * stiffness;
    m_inv_b_ = m_inv * damping;
  }

  Eigen::Vector2d torque(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot, const Eigen::Vector2d& f_int) const {
    const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
    const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
    const double s12 = s1 * c2 + c1 * s2, c12 = c1 * c2 - s1 * s2;
    Eigen::Matrix2d j;
    j << -l1_ * s1 - l2_ * s12, -l2_ * s12, l1_ * c1 + l2_ * c12, l2_ * c12;
    const Eigen::Vector2d x(l1_ * c1 + l2_ * c12, l1_ * s1 + l2_ * s12);
    const Eigen::Vector2d xdot = j * qdot;
    const double w1 = qdot(0), w12 = qdot(0) + qdot(1);
    const Eigen::Vector2d jdot_qdot(-l1_ * c1 * w1 * w1 - l2_ * c12 * w12 * w12,
                                    -l1_ * s1 * w1 * w1 - l2_ * s12 * w12 * w12);
    // xddot* = M^-1 K (x_0 - x) - M^-1 B xdot - M^-1 F_int   (xdot_0 = 0: x_0 held)
    const Eigen::Vector2d xddot = m_inv_k_ * (x0_ - x) - m_inv_b_ * xdot - m_inv_ * f_int;
    // qddot = J^-1 (xddot* - Jdot qdot), the 2 x 2 inverse by its adjugate
    const Eigen::Vector2d a = xddot - jdot_qdot;
    const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
    const Eigen::Vector2d qddot((j(1, 1) * a(0) - j(0, 1) * a(1)) / det, (j(0, 0) * a(1) - j(1, 0) * a(0)) / det);
    // H and h of Eq. 25 (no gravity)
    const double h12 = h22_ + b_ * c2;
    const double h11 = h11_const_ + 2.0 * b_ * c2;
    const double bs = b_ * s2;
    const Eigen::Vector2d h(-bs * (2.0 * qdot(0) * qdot(1) + qdot(1) * qdot(1)), bs * qdot(0) * qdot(0));
    // tau = J^T F_int + h + H qddot
    return j.transpose() * f_int + h + Eigen::Vector2d(h11 * qddot(0) + h12 * qddot(1), h12 * qddot(0) + h22_ * qddot(1));
  }

 private:
  double l1_, l2_;
  Eigen::Vector2d x0_;
  double h11_const_, h22_, b_;
  Eigen::Matrix2d m_inv_, m_inv_k_, m_inv_b_;
};

}  // namespace impctl::bench
