// Accuracy: the exact (matrix-exponential) responses against RK4, and what they must show.
#include <gtest/gtest.h>

#include "impctl/analysis1d/accuracy.hpp"
#include "test_support.hpp"

namespace impctl::analysis1d {
namespace {

// classical RK4 on Xdot = A X + B V, V held
Eigen::Vector4d rk4(const ClosedLoop& loop, Eigen::Vector4d x, const Eigen::Vector3d& v, double duration, int steps) {
  const double h = duration / steps;
  const auto f = [&](const Eigen::Vector4d& s) -> Eigen::Vector4d { return loop.a * s + loop.b * v; };
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector4d k1 = f(x);
    const Eigen::Vector4d k2 = f(x + 0.5 * h * k1);
    const Eigen::Vector4d k3 = f(x + 0.5 * h * k2);
    const Eigen::Vector4d k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

TEST(Accuracy, ExactResponseAgreesWithRk4) {
  const Params p = paper_example();
  const ModelErrors e{0.2, -0.3, 0.1};
  for (Method m : kAllMethods) {
    const ClosedLoop loop = compose_closed_loop(p, m, e);
    const Eigen::Vector4d x0(0.001, -0.002, 0.01, 0.0);
    const Eigen::Vector3d v(0.01, 0.0, 2.0);
    const auto exact = exact_response(loop, x0, v, 0.5, 6);  // t = 0, 0.1, ..., 0.5
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector4d ref = rk4(loop, x0, v, 0.1 * k, 1000 * k + 1);
      EXPECT_LT((exact.col(k).head<2>() - ref.head<2>()).cwiseAbs().maxCoeff(), test::kRk4AgreementTol)
          << method_name(m) << " t=" << 0.1 * k;
    }
  }
}

TEST(Accuracy, SteadyStateOfForceStepIsTheImpedanceCompliance) {
  // x_m(inf) = -F / K_m: the impedance yields under the force it exerts (sign convention)
  const Params p = paper_example();
  const ClosedLoop loop = compose_closed_loop(p, Method::kDynamicsBased);
  const auto states = exact_response(loop, Eigen::Vector4d::Zero(), Eigen::Vector3d(0, 0, 35.0), 5.0, 2);
  EXPECT_NEAR(states(kXm, 1), -35.0 / p.impedance.stiffness, test::kNumericAbsTol);
  EXPECT_NEAR(states(kXp, 1), -35.0 / p.impedance.stiffness, test::kNumericAbsTol);
}

TEST(Accuracy, DynamicsBasedWithPerfectModelIsExact) {
  const Accuracy a = accuracy(paper_example(), Method::kDynamicsBased, AccuracySettings{});
  EXPECT_NEAR(a.eigen_distance, 0.0, test::kRoundoffTol);
  EXPECT_LT(a.force_step.peak, test::kRoundoffTol);
  EXPECT_LT(a.x0_step.peak, test::kRoundoffTol);
  EXPECT_LT(a.offset.peak, test::kRoundoffTol);
  EXPECT_GT(a.force_step.reference_peak, 1e-4);  // the response itself is not trivial
}

TEST(Accuracy, PositionBasedShowsItsInnerLoopOnlyWhenDisplaced) {
  // with a state-independent force and no initial discrepancy, PB-IC tracks x_m exactly; once the
  // plant is displaced from the model it returns with the inner loop's dynamics (Sec. 2.2.3)
  const Accuracy a = accuracy(paper_example(), Method::kPositionBased, AccuracySettings{});
  EXPECT_LT(a.force_step.peak, test::kRoundoffTol);
  EXPECT_LT(a.x0_step.peak, test::kRoundoffTol);
  EXPECT_GT(a.offset.peak, 0.5 * AccuracySettings{}.offset);
  EXPECT_GT(a.eigen_distance, 40.0);
}

TEST(Accuracy, ModelErrorsCostDynamicsBasedAccuracy) {
  Params p = paper_example();
  p.errors = {0.5, 0.0, 0.0};
  const Accuracy a = accuracy(p, Method::kDynamicsBased, AccuracySettings{});
  EXPECT_GT(a.force_step.peak, 1e-3 * a.force_step.reference_peak);
  EXPECT_GT(a.eigen_distance, 0.1);
}

TEST(Accuracy, PairDistanceByHand) {
  EigenPair a, b;
  a.first = {-1.0, 2.0};
  a.second = {-1.0, -2.0};
  b.first = {-4.0, -2.0};  // the same pair listed the other way round, shifted by 3
  b.second = {-4.0, 2.0};
  EXPECT_DOUBLE_EQ(pair_distance(a, b), 3.0);
}

TEST(Accuracy, SettingsValidation) {
  AccuracySettings s;
  s.duration = -1.0;
  s.samples = 1;
  s.force_step = std::numeric_limits<double>::infinity();
  const ParamErrors e = validate(s);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].field, "accuracy.force_step");
  EXPECT_EQ(e[1].field, "accuracy.duration");
  EXPECT_EQ(e[2].field, "accuracy.samples");
}

}  // namespace
}  // namespace impctl::analysis1d
