// Stable intervals: closed form against bisection, and the boundaries themselves.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/analysis1d/robustness.hpp"
#include "test_support.hpp"

namespace impctl::analysis1d {
namespace {

// all four eigenvalues of the composed loop, by a general solver
Eigen::Vector4cd eigenvalues(const Params& p, Method m, const ModelErrors& e) {
  return Eigen::EigenSolver<Eigen::Matrix4d>(compose_closed_loop(p, m, e).a, false).eigenvalues();
}

double max_real(const Params& p, Method m, const ModelErrors& e) {
  return eigenvalues(p, m, e).real().maxCoeff();
}

double min_abs_real(const Params& p, Method m, const ModelErrors& e) {
  return eigenvalues(p, m, e).real().cwiseAbs().minCoeff();
}

void expect_boundary(const Params& p, Method m, const ModelErrors& d, double t, double outward, const std::string& what) {
  const ModelErrors at = along(p.errors, d, t);
  // an eigenvalue on the imaginary axis (scaled by the loop's size)
  const double scale = std::max(1.0, eigenvalues(p, m, at).cwiseAbs().maxCoeff());
  EXPECT_LT(min_abs_real(p, m, at), 1e-6 * scale) << what;
  // stable just inside, unstable just outside
  const double delta = 1e-6 * std::max(1.0, std::abs(t));
  EXPECT_LT(max_real(p, m, along(p.errors, d, t - outward * delta)), 0.0) << what << " inside";
  EXPECT_GT(max_real(p, m, along(p.errors, d, t + outward * delta)), 0.0) << what << " outside";
}

TEST(Robustness, PaperExampleIntervalsClosedForm) {
  const Params p = paper_example();
  const RobustnessSettings s;
  // eps_B < zeta_0 omega_0 / (zeta_p omega_p), eps_K < omega_0^2 / omega_p^2 (Table 2)
  const double zw_p = p.plant.damping / p.plant.mass / 2.0;
  const double w2_p = p.plant.stiffness / p.plant.mass;
  const struct {
    Method m;
    double eps_b, eps_k;
  } expected[] = {{Method::kDynamicsBased, (350.0 / 30.0 / 2.0) / zw_p, (3500.0 / 30.0) / w2_p},
                  {Method::kPositionBased, 46.0 / zw_p, 4318.0 / w2_p},
                  {Method::kInstantaneousModel, table1_poly(p, Method::kInstantaneousModel).a1 / 2.0 / zw_p,
                   table1_poly(p, Method::kInstantaneousModel).a0 / w2_p}};
  for (const auto& e : expected) {
    const StableInterval b = stable_interval(p, e.m, ErrorAxis::kDamping, s);
    EXPECT_NEAR(b.upper, e.eps_b, test::kRoundoffTol) << method_name(e.m);
    EXPECT_EQ(b.upper_end, IntervalEnd::kStabilityLost);
    EXPECT_EQ(b.lower, -5.0);
    EXPECT_EQ(b.lower_end, IntervalEnd::kSearchRange);
    const StableInterval k = stable_interval(p, e.m, ErrorAxis::kStiffness, s);
    if (e.eps_k < 5.0) {
      EXPECT_NEAR(k.upper, e.eps_k, test::kRoundoffTol) << method_name(e.m);
      EXPECT_EQ(k.upper_end, IntervalEnd::kStabilityLost);
    } else {  // PB-IC: 9.25, beyond the default range
      EXPECT_EQ(k.upper, 5.0);
      EXPECT_EQ(k.upper_end, IntervalEnd::kSearchRange);
    }
    // a mass error alone never destabilises (Table 2: zeta scales by sqrt(1 + eps_M))
    const StableInterval mi = stable_interval(p, e.m, ErrorAxis::kMass, s);
    EXPECT_EQ(mi.lower, -1.0);
    EXPECT_EQ(mi.lower_end, IntervalEnd::kDomain);
    EXPECT_EQ(mi.upper, 5.0);
  }
  // Fig. 2: DB-IC loses stability at smaller damping errors than IM-IC, IM-IC before PB-IC
  const double db = stable_interval(p, Method::kDynamicsBased, ErrorAxis::kDamping, s).upper;
  const double im = stable_interval(p, Method::kInstantaneousModel, ErrorAxis::kDamping, s).upper;
  const double pb = stable_interval(p, Method::kPositionBased, ErrorAxis::kDamping, s).upper;
  EXPECT_LT(db, im);
  EXPECT_LT(im, pb);
}

TEST(Robustness, ClosedFormEqualsBisectionAlongRandomDirections) {
  std::mt19937_64 rng(test::kSeed + 6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int boundaries = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Params p = test::random_params(rng);
    p.errors = {0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)};
    const ModelErrors d = trial % 4 == 0 ? ModelErrors{1, 0, 0}
                          : trial % 4 == 1 ? ModelErrors{0, 1, 0}
                          : trial % 4 == 2 ? ModelErrors{0, 0, 1}
                                           : ModelErrors{u(rng), u(rng), u(rng)};
    for (Method m : kAllMethods) {
      const StableInterval c = stable_interval_closed_form(p, m, d, -5.0, 5.0);
      const StableInterval b = stable_interval_bisection(p, m, d, -5.0, 5.0, test::kBisectionTol, 2001);
      const std::string what = std::string(method_name(m)) + " trial " + std::to_string(trial);
      ASSERT_EQ(c.nominal_stable, b.nominal_stable) << what;
      if (!c.nominal_stable) continue;
      EXPECT_NEAR(c.lower, b.lower, 2 * test::kBisectionTol) << what;
      EXPECT_NEAR(c.upper, b.upper, 2 * test::kBisectionTol) << what;
      EXPECT_EQ(c.lower_end, b.lower_end) << what;
      EXPECT_EQ(c.upper_end, b.upper_end) << what;
      if (c.upper_end == IntervalEnd::kStabilityLost) {
        expect_boundary(p, m, d, c.upper, +1.0, what + " upper");
        ++boundaries;
      }
      if (c.lower_end == IntervalEnd::kStabilityLost) {
        expect_boundary(p, m, d, c.lower, -1.0, what + " lower");
        ++boundaries;
      }
    }
  }
  EXPECT_GT(boundaries, 50);  // the test saw many real boundaries, not only range ends
}

TEST(Robustness, UnstableNominalGivesEmptyInterval) {
  Params p = paper_example();
  p.errors.eps_b = 0.3;  // beyond DB-IC's 0.0625
  const StableInterval s = stable_interval(p, Method::kDynamicsBased, ErrorAxis::kDamping, RobustnessSettings{});
  EXPECT_FALSE(s.nominal_stable);
  EXPECT_TRUE(std::isnan(s.lower));
  const StableInterval n = stable_interval_numeric(p, Method::kDynamicsBased, ErrorAxis::kDamping, RobustnessSettings{});
  EXPECT_FALSE(n.nominal_stable);
}

TEST(Robustness, IntervalIsAroundTheConfiguredErrors) {
  // with eps_M = 1 (mass overestimated twice), damping tolerance of DB-IC doubles (Table 2)
  Params p = paper_example();
  const double base = stable_interval(p, Method::kDynamicsBased, ErrorAxis::kDamping, RobustnessSettings{}).upper;
  p.errors.eps_m = 1.0;
  const double doubled = stable_interval(p, Method::kDynamicsBased, ErrorAxis::kDamping, RobustnessSettings{}).upper;
  EXPECT_NEAR(doubled, 2.0 * base, test::kRoundoffTol);
}

TEST(Robustness, SettingsValidation) {
  RobustnessSettings s;
  s.range_lower = 1.0;
  s.range_upper = -1.0;
  s.tolerance = 0.0;
  s.scan_points = 2;
  const ParamErrors e = validate(s);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].field, "robustness.range");
  EXPECT_EQ(e[1].field, "robustness.tolerance");
  EXPECT_EQ(e[2].field, "robustness.scan_points");
}

}  // namespace
}  // namespace impctl::analysis1d
