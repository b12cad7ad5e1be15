#include "impctl/analysis1d/closed_forms.hpp"

#include <cmath>

namespace impctl::analysis1d {

CharPoly2 model_poly(const MassSpringDamper& m) { return CharPoly2{m.damping / m.mass, m.stiffness / m.mass}; }

namespace {
// omega_m^2 and 2 zeta_m omega_m of the desired impedance
struct ModelCoefficients {
  double omega_sq;
  double two_zeta_omega;
};
ModelCoefficients model_coefficients(const Params& p) {
  const CharPoly2 m = model_poly(p.impedance);
  return ModelCoefficients{m.a0, m.a1};
}
}  // namespace

CharPoly2 table1_poly(const Params& p, Method method) {
  const auto [w2, tzw] = model_coefficients(p);
  switch (method) {
    case Method::kDynamicsBased:
      return CharPoly2{tzw, w2};
    case Method::kPositionBased:
      return CharPoly2{p.pb.d_gain, p.pb.p_gain};
    case Method::kInstantaneousModel: {
      const double dt = p.im_step;
      const double P = p.im.p_gain;
      const double D = p.im.d_gain;
      switch (p.im_predictor) {
        case IntegrationScheme::kEuler: {
          const double c = 1.0 + dt * (D - tzw);
          return CharPoly2{tzw * c - (P - w2) * dt, w2 * c};
        }
        case IntegrationScheme::kSemiImplicitEuler: {
          const double c = 1.0 + dt * (D - tzw) + dt * dt * (P - w2);
          return CharPoly2{tzw * c - (P - w2) * dt, w2 * c};
        }
        case IntegrationScheme::kRk4:
        case IntegrationScheme::kExact: {
          // a_cmd at V = 0, from the one-step map of the model z' = Phi z (z = [x; xdot]):
          //   x' = Phi00 x + Phi01 v,  v' = Phi10 x + Phi11 v,  a' = -w2 x' - tzw v'
          //   a_cmd = a' + D (v' - v) + P (x' - x) = k_x x + k_v v
          const Eigen::Matrix<double, 1, 1> kx{-w2};
          const Eigen::Matrix<double, 1, 1> kv{-tzw};
          const Eigen::Matrix<double, 1, 3> ku = Eigen::Matrix<double, 1, 3>::Zero();
          const auto step = discretize_second_order(kx, kv, ku, dt, p.im_predictor);
          const Eigen::Matrix2d phi = step.phi;
          const double k_x = -w2 * phi(0, 0) - tzw * phi(1, 0) + D * phi(1, 0) + P * (phi(0, 0) - 1.0);
          const double k_v = -w2 * phi(0, 1) - tzw * phi(1, 1) + D * (phi(1, 1) - 1.0) + P * phi(0, 1);
          return CharPoly2{-k_v, -k_x};
        }
      }
      break;
    }
  }
  return CharPoly2{};
}

double table1_im_zeta(const Params& p) {
  const auto [w2, tzw] = model_coefficients(p);
  const double wm = std::sqrt(w2);
  const double zm = tzw / (2.0 * wm);
  const double c = 1.0 + p.im_step * (p.im.d_gain - tzw);
  return std::sqrt(c) * (zm - (p.im.p_gain - w2) * p.im_step / (2.0 * wm * c));
}

CharPoly2 table1_im_as_printed(const Params& p) {
  const auto [w2, tzw] = model_coefficients(p);
  const double wm = std::sqrt(w2);
  const double zm = tzw / (2.0 * wm);
  const double c = 1.0 + p.im_step * (p.im.d_gain - tzw);
  const double zeta0 = std::sqrt(c) * (zm + (p.im.p_gain - w2) * p.im_step / (2.0 * wm * c));
  const double omega0_sq = w2 * c;
  return CharPoly2{2.0 * zeta0 * std::sqrt(omega0_sq), omega0_sq};
}

std::array<std::complex<double>, 2> eq22_as_printed(const Params& p) {
  const auto [w2, tzw] = model_coefficients(p);
  const double wm = std::sqrt(w2);
  const double zm = tzw / (2.0 * wm);
  const double dt = p.im_step;
  const double real = wm * zm * (1.0 + (p.im.d_gain - 2.0 * wm * zm) * dt) + (p.im.p_gain - w2) * dt / 2.0;
  const std::complex<double> root = std::sqrt(std::complex<double>(real * real - 1.0, 0.0));
  return {-real + root, -real - root};
}

CharPoly2 table2_poly(const CharPoly2& nominal, const MassSpringDamper& plant, const ModelErrors& e) {
  const double two_zeta_omega_p = plant.damping / plant.mass;
  const double omega_p_sq = plant.stiffness / plant.mass;
  return CharPoly2{(1.0 + e.eps_m) * nominal.a1 - two_zeta_omega_p * e.eps_b,
                   (1.0 + e.eps_m) * nominal.a0 - omega_p_sq * e.eps_k};
}

ZetaOmegaSq table2_mass_row(double zeta0, double omega0, double eps_m) {
  return ZetaOmegaSq{std::sqrt(1.0 + eps_m) * zeta0, (1.0 + eps_m) * omega0 * omega0};
}

ZetaOmegaSq table2_damping_row(double zeta0, double omega0, double zeta_p, double omega_p, double eps_b) {
  return ZetaOmegaSq{(1.0 - zeta_p * omega_p / (zeta0 * omega0) * eps_b) * zeta0, omega0 * omega0};
}

ZetaOmegaSq table2_stiffness_row(double zeta0, double omega0, double omega_p, double eps_k) {
  const double ratio = 1.0 - omega_p * omega_p / (omega0 * omega0) * eps_k;
  return ZetaOmegaSq{zeta0 / std::sqrt(ratio), ratio * omega0 * omega0};
}

}  // namespace impctl::analysis1d
