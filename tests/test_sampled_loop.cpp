// The sampled-data 1-D loops (sampled_loop.hpp) and the polynomial families they rest on
// (polynomial_family.hpp): hand-derived closed forms, brute force, the continuous analysis as
// the limit, and the exact stable intervals against scan and bisection.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/polynomial_family.hpp"
#include "impctl/analysis1d/sampled_loop.hpp"
#include "build_kind.hpp"
#include "test_support.hpp"
#include "tolerances.hpp"

namespace impctl::analysis1d {
namespace {


Eigen::VectorXd coefficients(std::initializer_list<double> c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  Eigen::Index i = 0;
  for (double x : c) v(i++) = x;
  return v;
}

TEST(PolynomialFamily, RootsAndCoefficientsRoundTrip) {
  // (z - 0.5)(z^2 + 0.2 z + 0.5) = z^3 - 0.3 z^2 + 0.4 z - 0.25
  const Eigen::VectorXd c = coefficients({-0.25, 0.4, -0.3, 1.0});
  const Eigen::VectorXcd r = poly_roots(c);
  ASSERT_EQ(r.size(), 3);
  EXPECT_TRUE(poly_from_roots(r).isApprox(c, test::kEigenRelTol));
  for (Eigen::Index i = 0; i < r.size(); ++i) EXPECT_LT(std::abs(poly_value(c, r(i))), test::kNumericAbsTol);
  EXPECT_NEAR(spectral_radius(c), std::sqrt(0.5), test::kEigenRelTol);
}

TEST(PolynomialFamily, CrossingsOfHandCases) {
  // z^2 + t: roots +-i sqrt(t) reach |z| = 1 at t = 1 (z = i), +-sqrt(-t) at t = -1 (z = 1 and
  // z = -1: two crossings at one t)
  CrossingSearch s = circle_crossings(coefficients({0.0, 0.0, 1.0}), coefficients({1.0, 0.0, 0.0}), 1.0);
  ASSERT_EQ(s.crossings.size(), 3u);
  EXPECT_NEAR(s.crossings[0].t, -1.0, test::kNumericAbsTol);
  EXPECT_NEAR(s.crossings[1].t, -1.0, test::kNumericAbsTol);
  EXPECT_NEAR(std::abs(s.crossings[0].z.real()), 1.0, test::kNumericAbsTol);
  EXPECT_NEAR(s.crossings[0].z.real() + s.crossings[1].z.real(), 0.0, test::kNumericAbsTol);
  EXPECT_NEAR(s.crossings[2].t, 1.0, test::kNumericAbsTol);
  EXPECT_NEAR(std::abs(s.crossings[2].z - std::complex<double>(0.0, 1.0)), 0.0, test::kNumericAbsTol);
  EXPECT_FALSE(s.degenerate);
  // z - 0.5 + t: the root 0.5 - t is on |z| = 0.8 at t = -0.3 and t = 1.3
  s = circle_crossings(coefficients({-0.5, 1.0}), coefficients({1.0, 0.0}), 0.8);
  ASSERT_EQ(s.crossings.size(), 2u);
  EXPECT_NEAR(s.crossings[0].t, -0.3, test::kNumericAbsTol);
  EXPECT_NEAR(s.crossings[1].t, 1.3, test::kNumericAbsTol);
  // z^2 + t z + 1 has both roots on the circle for every |t| < 2: degenerate, reported
  EXPECT_TRUE(circle_crossings(coefficients({1.0, 0.0, 1.0}), coefficients({0.0, 1.0, 0.0}), 1.0).degenerate);
}

TEST(PolynomialFamily, CrossingsAgreeWithABruteForceScan) {
  // random monic families of degree 2..6: every change of the spectral radius across 1 on a fine
  // scan of t lies within one scan step of a crossing found, and every crossing found has a root
  // on the circle
  std::mt19937_64 rng(test::kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int changes = 0;
  // 40 families; under the sanitizers (make test's second build) the first 10
  const int cases = test::kSanitizedBuild ? 10 : 40;
  for (int c = 0; c < cases; ++c) {
    const int n = 2 + c % 5;
    Eigen::VectorXd p0(n + 1), dp = Eigen::VectorXd::Zero(n + 1);
    for (int j = 0; j < n; ++j) {
      p0(j) = 0.6 * u(rng);
      dp(j) = 0.5 * u(rng);
    }
    p0(n) = 1.0;
    const CrossingSearch s = circle_crossings(p0, dp, 1.0);
    ASSERT_FALSE(s.degenerate);
    for (const CircleCrossing& x : s.crossings) {
      const Eigen::VectorXcd r = poly_roots(p0 + x.t * dp);
      EXPECT_LT((r.cwiseAbs().array() - 1.0).abs().minCoeff(), 1e-7) << "case " << c << " t " << x.t;
    }
    constexpr double kStep = 2e-3;
    double previous = spectral_radius(p0 - 3.0 * dp) - 1.0;
    for (double t = -3.0 + kStep; t <= 3.0; t += kStep) {
      const double now = spectral_radius(p0 + t * dp) - 1.0;
      if ((now < 0.0) != (previous < 0.0)) {
        ++changes;
        bool near = false;
        for (const CircleCrossing& x : s.crossings) near |= x.t >= t - kStep - 1e-9 && x.t <= t + 1e-9;
        EXPECT_TRUE(near) << "case " << c << ": the radius crosses 1 between t = " << t - kStep << " and " << t;
      }
      previous = now;
    }
  }
  EXPECT_GT(changes, cases / 2);  // the families do cross
}

TEST(PolynomialFamily, ASegmentOfStablePolynomialsCanLeaveTheDisc) {
  // the Schur region of cubics is not convex: two stable ends, an unstable middle. This is why the
  // sampled-data box proof checks the Edge Theorem's edges and not only the vertices. (On the
  // 1-D loops themselves no axis-parallel edge like this turned up in 400 000 random trials:
  // docs/tuning.md.)
  const Eigen::VectorXd p0 = coefficients({-0.096, 1.113, -1.994, 1.0}), p1 = coefficients({0.388, 1.378, 1.548, 1.0});
  ASSERT_LT(spectral_radius(p0), 1.0);
  ASSERT_LT(spectral_radius(p1), 1.0);
  ASSERT_GT(spectral_radius(0.5 * (p0 + p1)), 1.1);
  const SegmentCheck s = segment_stays_inside(p0, p1, 1.0);
  EXPECT_FALSE(s.stays_inside);
  ASSERT_EQ(s.crossings.size(), 2u);  // out, and back in
  EXPECT_LT(spectral_radius((1.0 - 0.5 * s.crossings[0]) * p0 + 0.5 * s.crossings[0] * p1), 1.0);
  const double mid = 0.5 * (s.crossings[0] + s.crossings[1]);
  EXPECT_GT(spectral_radius((1.0 - mid) * p0 + mid * p1), 1.0);
  // and a segment that stays inside: two nearby stable cubics
  EXPECT_TRUE(segment_stays_inside(p0, coefficients({-0.09, 1.1, -1.99, 1.0}), 1.0).stays_inside);
}

TEST(SampledLoop, DbIcOnAPureMassIsTheHandDerivedZeroOrderHold) {
  // plant M_p xddot = tau (B_p = K_p = 0), impedance without damping, no errors: DB-IC commands
  // a = -omega^2 x held over T, so x' = x + T v - omega^2 T^2 / 2 x, v' = v - omega^2 T x, and
  //   det(zI - Phi) = z^2 - (2 - omega^2 T^2 / 2) z + 1 + omega^2 T^2 / 2
  // whose roots have |z|^2 = 1 + omega^2 T^2 / 2 > 1: sampling destabilises an undamped loop
  Params p = paper_example();
  p.plant = {2.0, 0.0, 0.0};
  p.impedance = {4.0, 0.0, 400.0};  // omega^2 = 100
  p.errors = {};
  SampledSettings s;
  s.period = 0.02;
  const double w2t2 = 100.0 * s.period * s.period;
  const Eigen::VectorXd c = controller_char_poly(p, Method::kDynamicsBased, p.errors, s);
  EXPECT_TRUE(c.isApprox(coefficients({1.0 + w2t2 / 2.0, -(2.0 - w2t2 / 2.0), 1.0}), test::kEigenRelTol)) << c.transpose();
  const SampledEigenAnalysis e = analyze_sampled(compose_sampled_loop(p, Method::kDynamicsBased, p.errors, s));
  EXPECT_NEAR(e.controller_radius, std::sqrt(1.0 + w2t2 / 2.0), test::kEigenRelTol);
  EXPECT_FALSE(e.stable);
  // one sample of delay: the torque of sample k acts over [k+1, k+2): the polynomial gains a degree
  s.delay = 1;
  EXPECT_EQ(controller_char_poly(p, Method::kDynamicsBased, p.errors, s).size(), 4);
}

TEST(SampledLoop, TheCharacteristicPolynomialIsAffineInTheErrors) {
  // what the exact intervals and the tuner's proof rest on (polynomial_family.hpp)
  const Params p = paper_example();
  SampledSettings s;
  s.period = 0.005;
  s.delay = 2;
  const ModelErrors a{-0.4, 0.3, -0.2}, b{0.8, -0.5, 0.6}, mid{0.2, -0.1, 0.2};
  for (Method m : kAllMethods) {
    const Eigen::VectorXd pa = controller_char_poly(p, m, a, s), pb = controller_char_poly(p, m, b, s);
    const Eigen::VectorXd pm = controller_char_poly(p, m, mid, s);
    EXPECT_LT((pm - 0.5 * (pa + pb)).cwiseAbs().maxCoeff(), 1e-10) << method_name(m);
  }
}

TEST(SampledLoop, TheContinuousAnalysisIsTheLimitAtFirstOrderInThePeriod) {
  // the s-plane equivalents ln(z) / T of the controller's pair approach the continuous pair
  // (Eqs. 10, 14, 22) as T -> 0, at first order: the zero-order hold delays the law by T / 2 on
  // average. Halving T halves the distance: log2 of the ratio within 0.1 of 1
  Params p = paper_example();
  p.errors = {0.2, 0.05, -0.3};
  for (Method m : kAllMethods) {
    const EigenAnalysis continuous = analyze_eigenvalues(compose_closed_loop(p, m));
    double distance[3];
    const double periods[] = {4e-4, 2e-4, 1e-4};
    for (int i = 0; i < 3; ++i) {
      SampledSettings s;
      s.period = periods[i];
      const SampledEigenAnalysis e = analyze_sampled(compose_sampled_loop(p, m, p.errors, s));
      distance[i] = sampled_pair_distance(e, continuous.controller);
      // the model's pair is stepped exactly: its equivalents are the continuous pair to roundoff
      EXPECT_LT(std::abs(e.model_s[0] - continuous.model.first) / continuous.model.omega, 1e-8) << method_name(m);
    }
    EXPECT_NEAR(std::log2(distance[0] / distance[1]), 1.0, test::kConvergenceOrderTol) << method_name(m);
    EXPECT_NEAR(std::log2(distance[1] / distance[2]), 1.0, test::kConvergenceOrderTol) << method_name(m);
    EXPECT_LT(distance[2], 0.05 * std::abs(continuous.controller.first)) << method_name(m);
  }
}

TEST(SampledLoop, ExactStableIntervalsAgreeWithScanAndBisection) {
  const Params p = paper_example();
  int lost = 0;
  for (double period : {0.01, 0.001}) {
    for (int delay : {0, 1}) {
      SampledSettings s;
      s.period = period;
      s.delay = delay;
      for (Method m : kAllMethods) {
        for (const ModelErrors& d : {ModelErrors{1, 0, 0}, ModelErrors{0, 1, 0}, ModelErrors{0, 0, 1}, ModelErrors{0.5, -1, 1}}) {
          const StableInterval exact = sampled_stable_interval(p, m, s, d, -5.0, 5.0);
          const StableInterval scan = sampled_stable_interval_bisection(p, m, s, d, -5.0, 5.0, test::kBisectionTol, 2001);
          const std::string what = std::string(method_name(m)) + " T " + std::to_string(period) + " delay " +
                                   std::to_string(delay) + " d [" + std::to_string(d.eps_m) + ", " +
                                   std::to_string(d.eps_b) + ", " + std::to_string(d.eps_k) + "]";
          ASSERT_EQ(exact.nominal_stable, scan.nominal_stable) << what;
          if (!exact.nominal_stable) continue;
          EXPECT_NEAR(exact.lower, scan.lower, 2.0 * test::kBisectionTol) << what;
          EXPECT_NEAR(exact.upper, scan.upper, 2.0 * test::kBisectionTol) << what;
          EXPECT_EQ(exact.lower_end, scan.lower_end) << what;
          EXPECT_EQ(exact.upper_end, scan.upper_end) << what;
          lost += (exact.lower_end == IntervalEnd::kStabilityLost) + (exact.upper_end == IntervalEnd::kStabilityLost);
        }
      }
    }
  }
  EXPECT_GT(lost, 20);  // most of these lines do end where stability is lost
}

TEST(SampledLoop, ValidationNamesTheField) {
  SampledSettings s;
  EXPECT_TRUE(validate(s).empty());
  s.period = 0.0;
  s.delay = -1;
  const ParamErrors e = validate(s, "--");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].field, "--period");
  EXPECT_EQ(e[1].field, "--delay");
}

}  // namespace
}  // namespace impctl::analysis1d
