// The damped task-to-joint map (damped_inverse.hpp): exact away from singular poses, bounded
// at them, continuous at the edge of the singular region; checked against Eigen's SVD.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <Eigen/SVD>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

const PlanarTwoLink kArm{PlanarTwoLinkParams{}};

Eigen::Matrix2d jacobian_at_elbow(double q2) { return kArm.jacobian(Eigen::Vector2d(0.3, q2)); }

double sigma_min_by_svd(const Eigen::Matrix2d& j) { return Eigen::JacobiSVD<Eigen::Matrix2d>(j).singularValues()(1); }

// Damping switched off (max_damping = 0, a legal setting) at an exactly singular pose: J J^T is
// singular. The map stays finite, the minimum-norm-like solve of an LDLT with its zero pivot
// dropped (as before the small tasks' cofactor inverse, which such a matrix must not reach); a NaN
// Jacobian is near singular and its map not finite (a guard then faults), as it always was.
TEST(DampedInverse, WithoutDampingASingularPoseStaysFiniteAndANanJacobianIsReported) {
  JacobianDamping undamped;
  undamped.max_damping = 0.0;
  const Eigen::Vector2d v(0.3, -0.7);
  const Eigen::Matrix2d j = jacobian_at_elbow(0.0);  // stretched: rank 1
  const DampedInverse inv(j, undamped);
  EXPECT_EQ(inv.conditioning().status, JacobianStatus::kNearSingular);
  const JointVector q = inv.solve(v);
  ASSERT_TRUE(q.allFinite()) << q.transpose();
  const Eigen::Matrix2d jjt = j * j.transpose();
  const Eigen::Vector2d expected = j.transpose() * jjt.ldlt().solve(v);
  EXPECT_LT((q - JointVector(expected)).norm(), test::kRoundoffTol * (1.0 + expected.norm()));

  Eigen::Matrix2d bad = jacobian_at_elbow(0.5);
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  const DampedInverse nan(bad, JacobianDamping{});
  EXPECT_EQ(nan.conditioning().status, JacobianStatus::kNearSingular);
  EXPECT_FALSE(nan.solve(v).allFinite());
}

TEST(DampedInverse, AwayFromSingularPosesItIsTheInverse) {
  const JacobianDamping rule;
  const Eigen::Vector2d v(0.3, -0.7);
  for (double q2 : {0.5, 1.0, 2.0, -1.2}) {
    const Eigen::Matrix2d j = jacobian_at_elbow(q2);
    const DampedInverse inv(j, rule);
    EXPECT_EQ(inv.conditioning().status, JacobianStatus::kRegular) << q2;
    EXPECT_EQ(inv.conditioning().damping, 0.0);
    EXPECT_NEAR(inv.conditioning().sigma_min, sigma_min_by_svd(j), test::kRoundoffTol) << q2;
    EXPECT_LT((inv.solve(v) - j.inverse() * v).norm(), test::kRoundoffTol * (j.inverse() * v).norm()) << q2;
  }
}

TEST(DampedInverse, InTheSingularRegionItIsBoundedByTheDamping) {
  const JacobianDamping rule;  // epsilon = lambda_max = 0.02 m
  const Eigen::Vector2d v(0.0, 1.0);  // along the arm at q1 = 0.3: the direction a straight arm cannot move
  for (double q2 : {0.05, 1e-3, 1e-6, 0.0}) {
    const Eigen::Matrix2d j = jacobian_at_elbow(q2);
    const DampedInverse inv(j, rule);
    const JacobianConditioning& c = inv.conditioning();
    EXPECT_EQ(c.status, JacobianStatus::kNearSingular) << q2;
    EXPECT_NEAR(c.sigma_min, sigma_min_by_svd(j), test::kNumericAbsTol) << q2;
    // the rule: lambda^2 = (1 - (sigma / epsilon)^2) lambda_max^2
    const double ratio = c.sigma_min / rule.singular_region;
    EXPECT_NEAR(c.damping * c.damping, (1.0 - ratio * ratio) * rule.max_damping * rule.max_damping, test::kRoundoffTol) << q2;
    // max over sigma of sigma / (sigma^2 + lambda^2) is 1 / (2 lambda)
    const Eigen::Vector2d qdot = inv.solve(v);
    ASSERT_TRUE(qdot.allFinite()) << q2;
    EXPECT_LE(qdot.norm(), v.norm() / (2.0 * c.damping) * (1.0 + test::kRoundoffTol)) << q2;
  }
  // the undamped inverse at q2 = 1e-3 would be hundreds of times larger
  const Eigen::Matrix2d j = jacobian_at_elbow(1e-3);
  const DampedInverse damped(j, rule);
  EXPECT_GT((j.inverse() * v).norm(), 100.0 * damped.solve(v).norm());
}

TEST(DampedInverse, TheDampingIsContinuousAtTheEdgeOfTheRegion) {
  const JacobianDamping rule;
  // find the elbow angle where sigma_min = epsilon by bisection, then step across it
  double lo = 1e-6, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sigma_min_by_svd(jacobian_at_elbow(mid)) < rule.singular_region ? lo : hi) = mid;
  }
  const DampedInverse inside(jacobian_at_elbow(lo - 1e-9), rule), outside(jacobian_at_elbow(hi + 1e-9), rule);
  EXPECT_EQ(inside.conditioning().status, JacobianStatus::kNearSingular);
  EXPECT_EQ(outside.conditioning().status, JacobianStatus::kRegular);
  // lambda = lambda_max sqrt(1 - r^2) ~ lambda_max sqrt(2 (1 - r)) just inside: continuous (with
  // an infinite slope at the edge, so its value is set by how far inside, not by a fixed margin)
  const double r = inside.conditioning().sigma_min / rule.singular_region;
  ASSERT_LT(1.0 - r, 1e-6);
  EXPECT_LE(inside.conditioning().damping, rule.max_damping * std::sqrt(2.0 * (1.0 - r)) * (1.0 + 1e-6));
  const Eigen::Vector2d v(0.1, 0.2);
  EXPECT_LT((inside.solve(v) - outside.solve(v)).norm(), 1e-5 * outside.solve(v).norm());
}

TEST(DampedInverse, ControllersAtAStraightArmGiveFiniteCommandsAndSaySo) {
  RobotScenario s = RobotScenario::paper_nominal();
  const PlanarTwoLinkModel belief(test::believed_arm(s));
  const TaskAxes axes = TaskAxes::planar_xy();
  const WallSlideTrajectory trajectory = scenario_trajectory(s);
  const ImpedanceModel model(s.impedance, 1e-3, IntegrationScheme::kExact);
  const PdInverseDynamicsLoop loop(s.pb_loop);
  const DynamicsBasedController db(belief, axes, model, trajectory);
  const PositionBasedController pb(belief, axes, model, trajectory, loop);
  ControllerInput in(2, 2);
  in.q = Eigen::Vector2d(0.0, 0.0);  // straight: singular
  in.qdot = Eigen::Vector2d(0.1, -0.2);
  in.F_int_W = Eigen::Vector2d(50.0, 0.0);
  for (const ImpedanceController* c : {static_cast<const ImpedanceController*>(&db), static_cast<const ImpedanceController*>(&pb)}) {
    ControllerData data = c->make_data();
    c->reset(in, data);
    ControllerOutput out = c->make_output();
    c->update(in, data, out);
    EXPECT_TRUE(out.tau.allFinite()) << method_name(c->method());
    EXPECT_EQ(out.jacobian.status, JacobianStatus::kNearSingular) << method_name(c->method());
  }
}

TEST(DampedInverse, TheRunMetricIsTheSmallestSingularValueAlongTheRun) {
  // DB-IC inverts J at the measured q: the metric must equal an SVD of J over the samples
  RobotScenario s = RobotScenario::paper_nominal();
  s.simulation.duration = 1.0;
  const auto run = run_robot_scenario(s, Method::kDynamicsBased);
  const PlanarTwoLink belief(test::believed_arm(s));
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& x : run.samples) smallest = std::min(smallest, sigma_min_by_svd(belief.jacobian(x.q)));
  EXPECT_NEAR(run.metrics.min_jacobian_sigma, smallest, test::kRoundoffTol);
  EXPECT_EQ(run.metrics.near_singular_cycles, 0);
}

TEST(DampedInverse, RuleParametersAreValidated) {
  JacobianDamping bad;
  bad.singular_region = 0.0;
  bad.max_damping = -1.0;
  const ParamErrors e = bad.validate("controllers.");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].field, "controllers.singular_region");
  EXPECT_EQ(e[1].field, "controllers.max_damping");
}

}  // namespace
}  // namespace impctl
