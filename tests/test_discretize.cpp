// One-step maps of a linear second-order system against a converged Taylor series of exp(A h).
#include <gtest/gtest.h>

#include "impctl/numeric/discretize.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

// reference: [Phi Gamma] from 40 terms of the exponential series of the augmented matrix
template <int N, int M>
DiscreteStep series_reference(const Eigen::Matrix<double, N, N>& kx, const Eigen::Matrix<double, N, N>& kv,
                                    const Eigen::Matrix<double, N, M>& ku, double h) {
  constexpr int K = 2 * N + M;
  Eigen::Matrix<double, K, K> z = Eigen::Matrix<double, K, K>::Zero();
  z.template block<N, N>(0, N).setIdentity();
  z.template block<N, N>(N, 0) = kx;
  z.template block<N, N>(N, N) = kv;
  z.template block<N, M>(N, 2 * N) = ku;
  z *= h;
  Eigen::Matrix<double, K, K> term = Eigen::Matrix<double, K, K>::Identity();
  Eigen::Matrix<double, K, K> sum = term;
  for (int k = 1; k < 40; ++k) {
    term = term * z / static_cast<double>(k);
    sum += term;
  }
  return {sum.template topLeftCorner<2 * N, 2 * N>(), sum.template topRightCorner<2 * N, M>()};
}

struct Model2d {
  Eigen::Matrix2d kx, kv;
  Eigen::Matrix<double, 2, 3> ku;
};
Model2d coupled_model() {
  Model2d m;
  m.kx << -625.0, 40.0, 40.0, -500.0;
  m.kv << -35.0, 2.0, 2.0, -30.0;
  m.ku << 625.0, 35.0, -0.01, 10.0, 3.0, 0.02;
  return m;
}

TEST(Discretize, ExactMatchesSeries) {
  const Model2d m = coupled_model();
  for (double h : {1e-4, 1e-3, 1e-2}) {
    const auto exact = discretize_second_order(m.kx, m.kv, m.ku, h, IntegrationScheme::kExact);
    const auto ref = series_reference<2, 3>(m.kx, m.kv, m.ku, h);
    EXPECT_LT((exact.phi - ref.phi).norm(), test::kRoundoffTol * ref.phi.norm()) << "h=" << h;
    EXPECT_LT((exact.gamma - ref.gamma).norm(), test::kRoundoffTol * ref.gamma.norm()) << "h=" << h;
  }
}

TEST(Discretize, LocalErrorOrders) {
  // halving h divides the one-step error by 2^(p+1): p = 1 for both Euler schemes, 4 for RK4
  const Model2d m = coupled_model();
  const struct {
    IntegrationScheme scheme;
    double expected_ratio;
  } cases[] = {{IntegrationScheme::kEuler, 4.0}, {IntegrationScheme::kSemiImplicitEuler, 4.0}, {IntegrationScheme::kRk4, 32.0}};
  for (const auto& c : cases) {
    auto error = [&](double h) {
      const auto s = discretize_second_order(m.kx, m.kv, m.ku, h, c.scheme);
      const auto ref = series_reference<2, 3>(m.kx, m.kv, m.ku, h);
      return (s.phi - ref.phi).norm();
    };
    const double ratio = error(2e-3) / error(1e-3);
    EXPECT_NEAR(ratio, c.expected_ratio, 0.15 * c.expected_ratio) << scheme_key(c.scheme);
  }
}

TEST(Discretize, SchemesByHand) {
  // 1-D: xddot = -4 x - 1 xdot + 2 u, h = 0.1
  const Eigen::Matrix<double, 1, 1> kx{-4.0}, kv{-1.0};
  const Eigen::Matrix<double, 1, 1> ku{2.0};
  const auto euler = discretize_second_order(kx, kv, ku, 0.1, IntegrationScheme::kEuler);
  EXPECT_DOUBLE_EQ(euler.phi(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(euler.phi(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(euler.phi(1, 0), -0.4);
  EXPECT_DOUBLE_EQ(euler.phi(1, 1), 0.9);
  EXPECT_DOUBLE_EQ(euler.gamma(1, 0), 0.2);
  EXPECT_DOUBLE_EQ(euler.gamma(0, 0), 0.0);
  const auto semi = discretize_second_order(kx, kv, ku, 0.1, IntegrationScheme::kSemiImplicitEuler);
  // v' = -0.4 x + 0.9 v + 0.2 u;  x' = x + 0.1 v' = 0.96 x + 0.09 v + 0.02 u
  EXPECT_DOUBLE_EQ(semi.phi(0, 0), 0.96);
  EXPECT_DOUBLE_EQ(semi.phi(0, 1), 0.09);
  EXPECT_DOUBLE_EQ(semi.gamma(0, 0), 0.02);
  EXPECT_DOUBLE_EQ(semi.phi(1, 1), 0.9);
}

TEST(Discretize, SchemeKeysRoundTrip) {
  for (auto s : {IntegrationScheme::kEuler, IntegrationScheme::kSemiImplicitEuler, IntegrationScheme::kRk4,
                 IntegrationScheme::kExact}) {
    EXPECT_EQ(scheme_from_key(scheme_key(s)), s);
  }
  EXPECT_FALSE(scheme_from_key("midpoint").has_value());
}

}  // namespace
}  // namespace impctl
