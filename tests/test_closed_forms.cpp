// Tables 1 and 2 (closed forms derived by hand) against the eigenvalues of the composed loops.
#include <gtest/gtest.h>

#include <algorithm>

#include "impctl/analysis1d/closed_forms.hpp"
#include "test_support.hpp"

namespace impctl::analysis1d {
namespace {

void expect_rel(double got, double want, double tol, const std::string& what) {
  EXPECT_LE(std::abs(got - want), tol * std::max(1.0, std::abs(want))) << what << ": got " << got << ", want " << want;
}

TEST(ClosedForms, Table1AgainstComposedLoopsForRandomParameters) {
  std::mt19937_64 rng(test::kSeed + 1);
  const IntegrationScheme schemes[] = {IntegrationScheme::kEuler, IntegrationScheme::kSemiImplicitEuler,
                                       IntegrationScheme::kRk4, IntegrationScheme::kExact};
  for (int trial = 0; trial < 300; ++trial) {
    Params p = test::random_params(rng);
    p.im_predictor = schemes[trial % 4];
    for (Method m : kAllMethods) {
      const EigenAnalysis e = analyze_eigenvalues(compose_closed_loop(p, m, ModelErrors{}));
      const CharPoly2 t1 = table1_poly(p, m);
      const std::string what = std::string(method_name(m)) + " " + std::string(scheme_key(p.im_predictor)) + " trial " +
                               std::to_string(trial);
      expect_rel(e.controller_poly.a0, t1.a0, test::kEigenRelTol, what + " omega0^2");
      expect_rel(e.controller_poly.a1, t1.a1, test::kEigenRelTol, what + " 2 zeta0 omega0");
    }
  }
}

TEST(ClosedForms, Table1ZetaFormOfInstantaneousModel) {
  std::mt19937_64 rng(test::kSeed + 2);
  for (int trial = 0; trial < 100; ++trial) {
    const Params p = test::random_params(rng);
    const EigenPair e = analyze_eigenvalues(compose_closed_loop(p, Method::kInstantaneousModel, ModelErrors{})).controller;
    if (!(e.omega_sq > 0.0)) continue;
    expect_rel(e.zeta, table1_im_zeta(p), test::kEigenRelTol, "zeta_0 trial " + std::to_string(trial));
  }
}

TEST(ClosedForms, Table1AsPrintedDiffersBySignOfPTerm) {
  // the printed zeta_0 equals the derived one with (P - omega_m^2) negated
  Params p = paper_example();
  const CharPoly2 printed = table1_im_as_printed(p);
  p.im.p_gain = 2.0 * p.impedance.stiffness / p.impedance.mass - p.im.p_gain;  // P -> 2 omega_m^2 - P
  const CharPoly2 derived_flipped = table1_poly(p, Method::kInstantaneousModel);
  expect_rel(printed.a1, derived_flipped.a1, test::kRoundoffTol, "2 zeta0 omega0");
  expect_rel(printed.a0, derived_flipped.a0, test::kRoundoffTol, "omega0^2");
}

TEST(ClosedForms, Table2RowsAgainstComposedLoops) {
  std::mt19937_64 rng(test::kSeed + 3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 200; ++trial) {
    const Params p = test::random_params(rng);
    const SecondOrderForm plant = to_second_order(p.plant);
    for (Method m : kAllMethods) {
      const EigenPair nominal = analyze_eigenvalues(compose_closed_loop(p, m, ModelErrors{})).controller;
      if (!(nominal.omega_sq > 0.0)) continue;
      const double eps = u(rng);
      const std::string what = std::string(method_name(m)) + " trial " + std::to_string(trial);
      const auto check = [&](const ModelErrors& e, const ZetaOmegaSq& row, const char* which) {
        const EigenPair got = analyze_eigenvalues(compose_closed_loop(p, m, e)).controller;
        expect_rel(got.omega_sq, row.omega_sq, test::kEigenRelTol, what + " " + which + " omega^2");
        if (got.omega_sq > 0.0) expect_rel(got.zeta, row.zeta, test::kEigenRelTol, what + " " + which + " zeta");
      };
      check({eps, 0, 0}, table2_mass_row(nominal.zeta, nominal.omega, eps), "eps_M");
      check({0, eps, 0}, table2_damping_row(nominal.zeta, nominal.omega, plant.zeta, plant.omega, eps), "eps_B");
      check({0, 0, eps}, table2_stiffness_row(nominal.zeta, nominal.omega, plant.omega, eps), "eps_K");
    }
  }
}

TEST(ClosedForms, Table2GeneralisedToSimultaneousErrors) {
  std::mt19937_64 rng(test::kSeed + 4);
  for (int trial = 0; trial < 200; ++trial) {
    const Params p = test::random_params(rng);
    const ModelErrors e = test::random_errors(rng);
    for (Method m : kAllMethods) {
      const CharPoly2 want = table2_poly(table1_poly(p, m), p.plant, e);
      const CharPoly2 got = analyze_eigenvalues(compose_closed_loop(p, m, e)).controller_poly;
      expect_rel(got.a0, want.a0, test::kEigenRelTol, "a0");
      expect_rel(got.a1, want.a1, test::kEigenRelTol, "a1");
    }
  }
}

TEST(EigenAnalysis, FourEigenvaluesAreTheModelAndControllerPairs) {
  std::mt19937_64 rng(test::kSeed + 5);
  for (int trial = 0; trial < 200; ++trial) {
    const Params p = test::random_params(rng);
    const ModelErrors e = test::random_errors(rng);
    for (Method m : kAllMethods) {
      const EigenAnalysis a = analyze_eigenvalues(compose_closed_loop(p, m, e));
      std::vector<std::complex<double>> expected = {a.model.first, a.model.second, a.controller.first,
                                                    a.controller.second};
      std::vector<std::complex<double>> got(a.eigenvalues.begin(), a.eigenvalues.end());
      // greedy matching: each solver eigenvalue to the nearest unused closed-form root
      const double scale = std::max({1.0, std::abs(expected[0]), std::abs(expected[2])});
      for (const auto& z : got) {
        auto best = std::min_element(expected.begin(), expected.end(), [&](const auto& l, const auto& r) {
          return std::abs(l - z) < std::abs(r - z);
        });
        // repeated roots (DB-IC nominal) are ill-conditioned for the solver: sqrt(eps) accuracy
        EXPECT_LT(std::abs(*best - z), 1e-6 * scale) << method_name(m) << " trial " << trial;
        expected.erase(best);
      }
      EXPECT_DOUBLE_EQ(a.max_real_part, std::max(a.eigenvalues[0].real(), a.eigenvalues[3].real()));
      EXPECT_EQ(a.stable, a.max_real_part < 0.0);
    }
  }
}

TEST(EigenAnalysis, PairFromPolyByHand) {
  // s^2 + 2 s + 5 = (s + 1)^2 + 4: -1 +- 2i, omega = sqrt 5, zeta = 1 / sqrt 5
  const EigenPair c = pair_from_poly({2.0, 5.0});
  EXPECT_DOUBLE_EQ(c.first.real(), -1.0);
  EXPECT_DOUBLE_EQ(c.first.imag(), 2.0);
  EXPECT_DOUBLE_EQ(c.second.imag(), -2.0);
  EXPECT_DOUBLE_EQ(c.omega, std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(c.zeta, 1.0 / std::sqrt(5.0));
  // s^2 + 9 s + 14 = (s + 2)(s + 7)
  const EigenPair r = pair_from_poly({9.0, 14.0});
  EXPECT_DOUBLE_EQ(r.first.real(), -2.0);
  EXPECT_DOUBLE_EQ(r.second.real(), -7.0);
  EXPECT_DOUBLE_EQ(r.first.imag(), 0.0);
  // s^2 - s - 2 = (s - 2)(s + 1): a saddle has no omega
  const EigenPair s = pair_from_poly({-1.0, -2.0});
  EXPECT_DOUBLE_EQ(s.first.real(), 2.0);
  EXPECT_DOUBLE_EQ(s.second.real(), -1.0);
  EXPECT_TRUE(std::isnan(s.omega));
}

}  // namespace
}  // namespace impctl::analysis1d
