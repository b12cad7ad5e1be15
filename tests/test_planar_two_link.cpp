// The planar two-link arm: kinematics against finite differences, dynamics against energy and
// hand calculations, inverse kinematics round trips.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <numbers>
#include <random>

#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/planar_two_link.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

constexpr double kFdStep = 1e-6;       // central differences
constexpr double kFdTol = 1e-8;        // ~ step^2 * |third derivative|, absolute
constexpr std::uint64_t kSeed = 25;    // Eq. 25

PlanarTwoLinkParams with_gravity() {
  PlanarTwoLinkParams p;
  p.gravity = {0.0, -9.81};
  return p;
}

Eigen::Vector2d random_q(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  return {u(rng), u(rng)};
}

TEST(PlanarTwoLink, ParamsOfEq25AreTheDefault) {
  const PlanarTwoLinkParams p;
  EXPECT_EQ(p.link1_length, 0.40);
  EXPECT_EQ(p.link2_length, 0.30);
  EXPECT_EQ(p.link1_mass, 8.0);
  EXPECT_EQ(p.link2_mass, 5.0);
  EXPECT_EQ(p.end_mass, 4.0);
  EXPECT_TRUE(p.validate().empty());
}

TEST(PlanarTwoLink, ValidationNamesEveryField) {
  PlanarTwoLinkParams p;
  p.link1_length = 0.0;
  p.link2_mass = -1.0;
  p.end_mass = std::nan("");
  p.link1_com_ratio = 1.5;
  p.gravity.y() = std::numeric_limits<double>::infinity();
  const ParamErrors e = p.validate();
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0].field, "robot.link1_length");
  EXPECT_EQ(e[1].field, "robot.link2_mass");
  EXPECT_EQ(e[2].field, "robot.end_mass");
  EXPECT_EQ(e[3].field, "robot.link1_com_ratio");
  EXPECT_EQ(e[4].field, "robot.gravity");
}

TEST(PlanarTwoLink, JacobianMatchesFiniteDifferences) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  std::mt19937_64 rng(kSeed);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d q = random_q(rng);
    Eigen::Matrix2d fd;
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq(i) = kFdStep;
      fd.col(i) = (arm.forward_kinematics(q + dq) - arm.forward_kinematics(q - dq)) / (2 * kFdStep);
    }
    EXPECT_LT((arm.jacobian(q) - fd).cwiseAbs().maxCoeff(), kFdTol) << q.transpose();
  }
}

TEST(PlanarTwoLink, JacobianDotQdotMatchesFiniteDifferences) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> w(-3.0, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d q = random_q(rng);
    const Eigen::Vector2d qdot(w(rng), w(rng));
    // d/dt [J(q(t)) qdot] along q(t) = q + t qdot
    const Eigen::Vector2d fd =
        (arm.jacobian(q + kFdStep * qdot) - arm.jacobian(q - kFdStep * qdot)) * qdot / (2 * kFdStep);
    EXPECT_LT((arm.jacobian_dot_qdot(q, qdot) - fd).cwiseAbs().maxCoeff(), 10 * kFdTol);
  }
}

TEST(PlanarTwoLink, InertiaIsSymmetricPositiveDefinite) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  std::mt19937_64 rng(kSeed + 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix2d h = arm.inertia(random_q(rng));
    EXPECT_EQ(h(0, 1), h(1, 0));
    EXPECT_GT(h(0, 0), 0.0);
    EXPECT_GT(h.determinant(), 0.0);
  }
}

TEST(PlanarTwoLink, InertiaByHandForPointMasses) {
  // all mass at the distal ends: H = [m1 l1^2 + M (l1^2 + l2^2 + 2 l1 l2 c2), M (l2^2 + l1 l2 c2); ., M l2^2]
  PlanarTwoLinkParams p;
  p.link1_com_ratio = p.link2_com_ratio = 1.0;
  p.link1_gyration_ratio = p.link2_gyration_ratio = 0.0;
  const PlanarTwoLink arm(p);
  const double big_m = 5.0 + 4.0, l1 = 0.4, l2 = 0.3;
  for (double q2 : {0.0, 0.7, 2.0}) {
    const Eigen::Matrix2d h = arm.inertia({0.3, q2});
    const double c2 = std::cos(q2);
    EXPECT_NEAR(h(0, 0), 8.0 * l1 * l1 + big_m * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2), test::kRoundoffTol);
    EXPECT_NEAR(h(0, 1), big_m * (l2 * l2 + l1 * l2 * c2), test::kRoundoffTol);
    EXPECT_NEAR(h(1, 1), big_m * l2 * l2, test::kRoundoffTol);
  }
  // uniform rods, straight arm: H22 = m2 l2^2 / 3 + m_e l2^2 about joint 2
  const PlanarTwoLink rods{PlanarTwoLinkParams{}};
  EXPECT_NEAR(rods.inertia({0.0, 0.0})(1, 1), 5.0 * 0.09 / 3.0 + 4.0 * 0.09, test::kRoundoffTol);
}

TEST(PlanarTwoLink, ForwardAfterInverseDynamicsReturnsTheAcceleration) {
  const PlanarTwoLink arm{with_gravity()};
  std::mt19937_64 rng(kSeed + 3);
  std::uniform_real_distribution<double> w(-5.0, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q = random_q(rng), qdot(w(rng), w(rng)), qddot(w(rng), w(rng));
    const Eigen::Vector2d tau = arm.inverse_dynamics(q, qdot, qddot);
    const Eigen::Vector2d back = arm.inertia(q).ldlt().solve(tau - arm.bias(q, qdot));
    EXPECT_LT((back - qddot).norm(), 0.1 * test::kNumericAbsTol);
  }
}

TEST(PlanarTwoLink, ZeroTorqueConservesEnergy) {
  // H and h come from separate formulas: only if h holds the Coriolis terms of this H (and the
  // gravity of this potential) is T + V constant
  const PlanarTwoLink arm{with_gravity()};
  Eigen::Vector4d s(0.3, 1.1, 2.0, -3.0);  // q, qdot
  auto energy = [&](const Eigen::Vector4d& z) { return arm.kinetic_energy(z.head<2>(), z.tail<2>()) + arm.potential_energy(z.head<2>()); };
  auto f = [&](const Eigen::Vector4d& z) {
    Eigen::Vector4d d;
    d.head<2>() = z.tail<2>();
    d.tail<2>() = arm.inertia(z.head<2>()).ldlt().solve(-arm.bias(z.head<2>(), z.tail<2>()));
    return d;
  };
  const double e0 = energy(s);
  const double h = 1e-4;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {  // 2 s
    const Eigen::Vector4d k1 = f(s), k2 = f(s + 0.5 * h * k1), k3 = f(s + 0.5 * h * k2), k4 = f(s + h * k3);
    s += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    worst = std::max(worst, std::abs(energy(s) - e0));
  }
  EXPECT_LT(worst, 1e-9 * std::abs(e0)) << "E0 = " << e0;
}

TEST(PlanarTwoLink, AnalyticInverseKinematicsRoundTripOnBothBranches) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  std::mt19937_64 rng(kSeed + 4);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> radius(0.11, 0.69);  // inside the annulus [0.1, 0.7]
  for (int trial = 0; trial < 200; ++trial) {
    const double r = radius(rng), a = angle(rng);
    const Eigen::Vector2d x(r * std::cos(a), r * std::sin(a));
    for (ElbowBranch b : {ElbowBranch::kUp, ElbowBranch::kDown}) {
      const IkResult ik = arm.inverse_kinematics(x, b);
      ASSERT_EQ(ik.status, IkStatus::kOk);
      EXPECT_LT((arm.forward_kinematics(ik.q) - x).norm(), test::kRoundoffTol);
      EXPECT_EQ(ik.q(1) > 0.0, b == ElbowBranch::kDown);
    }
  }
}

TEST(PlanarTwoLink, InverseKinematicsOutOfReach) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.8, 0.0), Eigen::Vector2d(0.05, 0.0), Eigen::Vector2d(0.0, -2.0)}) {
    const IkResult ik = arm.inverse_kinematics(x, ElbowBranch::kUp);
    EXPECT_EQ(ik.status, IkStatus::kOutOfReach) << x.transpose();
    EXPECT_TRUE(ik.q.allFinite());
    // the nearest point of the workspace, on the ray to x
    const Eigen::Vector2d reached = arm.forward_kinematics(ik.q);
    EXPECT_NEAR(reached.normalized().dot(x.normalized()), 1.0, test::kRoundoffTol);
  }
  const IkResult nan = arm.inverse_kinematics({std::nan(""), 0.1}, ElbowBranch::kUp);
  EXPECT_EQ(nan.status, IkStatus::kOutOfReach);
  EXPECT_TRUE(nan.q.allFinite());
}

TEST(PlanarTwoLink, NearestBranchIsContinuous) {
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  Eigen::Vector2d q = arm.inverse_kinematics({0.45, 0.0}, ElbowBranch::kDown).q;
  // follow a path; each solution is the one near the last: no jump between branches
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d x(0.45 + 0.1 * std::sin(0.1 * k), 0.1 * k / 100.0);
    const IkResult ik = arm.inverse_kinematics_near(x, q);
    ASSERT_EQ(ik.status, IkStatus::kOk);
    EXPECT_LT((ik.q - q).norm(), 0.2);
    q = ik.q;
  }
}

TEST(InverseKinematicsDls, AgreesWithTheAnalyticInverse) {
  // the DLS of any RobotModel (the controllers' Eq. 19), on the closed forms' model
  const PlanarTwoLink arm{PlanarTwoLinkParams{}};
  const PlanarTwoLinkModel model{PlanarTwoLinkParams{}};
  const TaskAxes axes = TaskAxes::planar_xy();
  RobotData scratch = model.make_data();
  std::mt19937_64 rng(kSeed + 5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d q_true(0.3 + 5 * u(rng), 1.0 + 2 * u(rng));
    const Eigen::Vector2d x = arm.forward_kinematics(q_true);
    const Eigen::Vector2d seed = q_true + Eigen::Vector2d(u(rng), u(rng));
    const IkResult ik = inverse_kinematics_dls(model, axes, x, seed, DlsSettings{}, scratch);
    ASSERT_EQ(ik.status, IkStatus::kOk) << trial;
    EXPECT_LT((arm.forward_kinematics(ik.q) - x).norm(), 0.1 * test::kNumericAbsTol);
    EXPECT_LT((ik.q - q_true).norm(), 1e-6);  // the same branch as the seed
  }
  const IkResult far =
      inverse_kinematics_dls(model, axes, Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.1, 0.5), DlsSettings{}, scratch);
  EXPECT_NE(far.status, IkStatus::kOk);
  EXPECT_TRUE(far.q.allFinite());
  EXPECT_GT(far.residual, 0.29);
}

}  // namespace
}  // namespace impctl
