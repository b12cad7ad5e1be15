// The paper's example (Sec. 3.5, 4.3): printed numbers that impctl must reproduce.
#include <gtest/gtest.h>

#include <cmath>

#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "tolerances.hpp"

namespace impctl::analysis1d {
namespace {

// |value - printed| within half a unit of the last printed digit
void expect_printed(double value, double printed, int decimals, const char* what) {
  EXPECT_LE(std::abs(value - printed), 0.5 * std::pow(10.0, -decimals) * (1 + test::kRoundoffTol)) << what << ": " << value;
}

TEST(PaperExample, SecondOrderFormOfEqs11And12) {
  const Params p = paper_example();
  const SecondOrderForm plant = to_second_order(p.plant);
  expect_printed(plant.zeta, 4.3205, 4, "zeta_p");
  expect_printed(plant.omega, 21.6025, 4, "omega_p");
  EXPECT_DOUBLE_EQ(plant.gain, 1.0 / 7.5);
  const SecondOrderForm model = to_second_order(p.impedance);
  expect_printed(model.zeta, 0.5401, 4, "zeta_m");
  expect_printed(model.omega, 10.8012, 4, "omega_m");
  EXPECT_DOUBLE_EQ(model.gain, 1.0 / 30.0);
  // "four times lower damping and four times higher inertia"
  EXPECT_DOUBLE_EQ(p.impedance.mass, 4.0 * p.plant.mass);
  EXPECT_DOUBLE_EQ(p.impedance.damping, p.plant.damping / 4.0);
}

TEST(PaperExample, SecondOrderRoundTrip) {
  const MassSpringDamper m{7.5, 1400.0, 3500.0};
  const MassSpringDamper back = from_second_order(to_second_order(m));
  EXPECT_NEAR(back.mass, m.mass, test::kRoundoffTol * m.mass);
  EXPECT_NEAR(back.damping, m.damping, test::kRoundoffTol * m.damping);
  EXPECT_NEAR(back.stiffness, m.stiffness, test::kRoundoffTol * m.stiffness);
}

TEST(PaperExample, GainsOfEq13) {
  const InnerLoopGains g = pd_gains_from_settling_time(0.1, 0.7);
  expect_printed(g.p_gain, 4318.0, 0, "P_PB");
  expect_printed(g.d_gain, 92.0, 0, "D_PB");
}

TEST(PaperExample, Eq14DynamicsBasedPair) {
  const EigenPair pair = analyze_eigenvalues(compose_closed_loop(paper_example(), Method::kDynamicsBased)).controller;
  expect_printed(pair.first.real(), -5.83, 2, "Re lambda_DB");
  expect_printed(pair.first.imag(), 9.1, 1, "Im lambda_DB");
  // and it coincides with the model's pair: two poles at each location
  const EigenPair model = analyze_eigenvalues(compose_closed_loop(paper_example(), Method::kDynamicsBased)).model;
  EXPECT_NEAR(std::abs(pair.first - model.first), 0.0, test::kRoundoffTol);
}

TEST(PaperExample, Eq15PositionBasedPair) {
  const EigenPair pair = analyze_eigenvalues(compose_closed_loop(paper_example(), Method::kPositionBased)).controller;
  expect_printed(pair.first.real(), -46.0, 0, "Re lambda_PB");
  expect_printed(pair.first.imag(), 46.9, 1, "Im lambda_PB");
}

TEST(PaperExample, Eq24InstantaneousModelPairAsDerived) {
  // Eq. 24 prints -10.1 +- 9.8i; the control law (and the Appendix) give -10.746 +- 9.438i.
  // This test pins the derived value and that it differs from the print (docs/paper-errata.md).
  const EigenPair pair = analyze_eigenvalues(compose_closed_loop(paper_example(), Method::kInstantaneousModel)).controller;
  // closed form: c = 1 + dt (D - 2 zeta_m omega_m), omega_0^2 = omega_m^2 c,
  // 2 zeta_0 omega_0 = 2 zeta_m omega_m c - (P - omega_m^2) dt
  const double c = 1.0 + 0.01 * (87.0 - 350.0 / 30.0);
  const double w02 = 3500.0 / 30.0 * c;
  const double a1 = 350.0 / 30.0 * c - (13.0 - 3500.0 / 30.0) * 0.01;
  EXPECT_NEAR(pair.first.real(), -a1 / 2.0, test::kRoundoffTol);
  EXPECT_NEAR(pair.first.imag(), std::sqrt(w02 - a1 * a1 / 4.0), test::kRoundoffTol);
  EXPECT_GT(std::abs(pair.first.real() - (-10.1)), 0.05);
  // it lies between DB-IC's and PB-IC's pair, as Sec. 4.3 says
  const Params p = paper_example();
  const double to_db = std::abs(pair.first - analyze_eigenvalues(compose_closed_loop(p, Method::kDynamicsBased)).controller.first);
  const double to_pb = std::abs(pair.first - analyze_eigenvalues(compose_closed_loop(p, Method::kPositionBased)).controller.first);
  EXPECT_LT(to_db, to_pb);
}

TEST(PaperExample, ShippedConfigIsTheBuiltInDefault) {
  const auto loaded =
      yaml::AnalysisConfigSource::from_file(std::string(IMPCTL_SOURCE_DIR) + "/configs/paper-1d.yaml").load();
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().message();
  const auto builtin = yaml::AnalysisConfigSource::builtin().load();
  ASSERT_TRUE(builtin.ok());
  EXPECT_EQ(yaml::to_yaml(loaded.config), yaml::to_yaml(builtin.config));
  EXPECT_EQ(yaml::to_yaml(builtin.config), yaml::to_yaml(AnalysisConfig{}));
}

}  // namespace
}  // namespace impctl::analysis1d
