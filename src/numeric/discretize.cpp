#include "impctl/numeric/discretize.hpp"

#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace impctl {

DiscreteStep discretize_second_order(const Eigen::MatrixXd& kx, const Eigen::MatrixXd& kv, const Eigen::MatrixXd& ku,
                                     double h, IntegrationScheme scheme) {
  const Eigen::Index n = kx.rows();
  const Eigen::Index m = ku.cols();
  if (n < 1 || kx.cols() != n || kv.rows() != n || kv.cols() != n || ku.rows() != n || m < 1) {
    throw std::invalid_argument("discretize_second_order: kx, kv must be n x n and ku n x m; got kx " +
                                std::to_string(kx.rows()) + " x " + std::to_string(kx.cols()) + ", kv " +
                                std::to_string(kv.rows()) + " x " + std::to_string(kv.cols()) + ", ku " +
                                std::to_string(ku.rows()) + " x " + std::to_string(ku.cols()));
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);

  // continuous-time form zdot = A z + B u
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n) = identity;
  a.bottomLeftCorner(n, n) = kx;
  a.bottomRightCorner(n, n) = kv;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * n, m);
  b.bottomRows(n) = ku;

  DiscreteStep step{Eigen::MatrixXd::Zero(2 * n, 2 * n), Eigen::MatrixXd::Zero(2 * n, m)};
  switch (scheme) {
    case IntegrationScheme::kEuler: {
      step.phi = Eigen::MatrixXd::Identity(2 * n, 2 * n) + h * a;
      step.gamma = h * b;
      break;
    }
    case IntegrationScheme::kSemiImplicitEuler: {
      // velocity first: xdot' = xdot + h (kx x + kv xdot + ku u); then x' = x + h xdot'
      step.phi.bottomLeftCorner(n, n) = h * kx;
      step.phi.bottomRightCorner(n, n) = identity + h * kv;
      step.phi.topLeftCorner(n, n) = identity + h * h * kx;
      step.phi.topRightCorner(n, n) = h * (identity + h * kv);
      step.gamma.bottomRows(n) = h * ku;
      step.gamma.topRows(n) = h * h * ku;
      break;
    }
    case IntegrationScheme::kRk4: {
      // RK4 applied to a linear system with held input is its 4th-order Taylor polynomial
      const Eigen::MatrixXd i2 = Eigen::MatrixXd::Identity(2 * n, 2 * n);
      const Eigen::MatrixXd ha = h * a;
      const Eigen::MatrixXd ha2 = ha * ha;
      const Eigen::MatrixXd ha3 = ha2 * ha;
      step.phi = i2 + ha + ha2 / 2.0 + ha3 / 6.0 + ha3 * ha / 24.0;
      step.gamma = h * (i2 + ha / 2.0 + ha2 / 6.0 + ha3 / 24.0) * b;
      break;
    }
    case IntegrationScheme::kExact: {
      // [Phi Gamma; 0 I] = exp([A B; 0 0] h)
      Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(2 * n + m, 2 * n + m);
      augmented.topLeftCorner(2 * n, 2 * n) = a * h;
      augmented.topRightCorner(2 * n, m) = b * h;
      const Eigen::MatrixXd e = augmented.exp();
      step.phi = e.topLeftCorner(2 * n, 2 * n);
      step.gamma = e.topRightCorner(2 * n, m);
      break;
    }
  }
  return step;
}

}  // namespace impctl
