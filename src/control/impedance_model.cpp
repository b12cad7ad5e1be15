#include "impctl/control/impedance_model.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "impctl/numeric/matrix_checks.hpp"

namespace impctl {

ImpedanceParams ImpedanceParams::identity(int m) {
  ImpedanceParams p;
  p.mass = p.damping = p.stiffness = TaskMatrix::Identity(m, m);
  return p;
}

ParamErrors ImpedanceParams::validate(const std::string& prefix, int task_size) const {
  ParamErrors errors;
  ParamChecker check(errors);
  const auto one = [&](const char* name, const TaskMatrix& m) {
    if (m.rows() != task_size || m.cols() != task_size) {
      check.fail(prefix + name, std::to_string(m.rows()) + " x " + std::to_string(m.cols()),
                 "must be " + std::to_string(task_size) + " x " + std::to_string(task_size) + " (the task's size)");
      return;
    }
    check_spd(check, prefix + name, m);
  };
  one("mass", mass);
  one("damping", damping);
  one("stiffness", stiffness);
  return errors;
}

namespace {

// The map at the task's size fixed at compile time (discretize.hpp): the matrix exponential of
// a fixed-size matrix, once, at construction.
template <int N>
void discretize_at(const TaskMatrix& kx_d, const TaskMatrix& kv_d, const TaskMatrix& minv_d, const TaskMatrix& k,
                   const TaskMatrix& b, double step, IntegrationScheme scheme, auto& phi, auto& gamma) {
  const Eigen::Matrix<double, N, N> kx = kx_d, kv = kv_d, minv = minv_d;
  Eigen::Matrix<double, N, 3 * N> ku;
  ku << minv * Eigen::Matrix<double, N, N>(k), minv * Eigen::Matrix<double, N, N>(b), -minv;
  const DiscreteStep<N, 3 * N> map = discretize_second_order<N, 3 * N>(kx, kv, ku, step, scheme);
  phi = map.phi;
  gamma = map.gamma;
}

}  // namespace

ImpedanceModel::ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme)
    : params_(params), step_(step), scheme_(scheme) {
  const int m = params.size();
  mass_inverse_ = params.mass.llt().solve(TaskMatrix::Identity(m, m));
  const TaskMatrix kx = -mass_inverse_ * params.stiffness;
  const TaskMatrix kv = -mass_inverse_ * params.damping;
  const TaskMatrix& k = params.stiffness;
  const TaskMatrix& b = params.damping;
  switch (m) {
    case 1: discretize_at<1>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    case 2: discretize_at<2>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    case 3: discretize_at<3>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    case 4: discretize_at<4>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    case 5: discretize_at<5>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    case 6: discretize_at<6>(kx, kv, mass_inverse_, k, b, step, scheme, phi_, gamma_); break;
    default: throw std::invalid_argument("ImpedanceModel: a task of " + std::to_string(m) + " coordinates; 1 to 6");
  }
}

void ImpedanceModel::step(TaskVector& x, TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
                          const TaskVector& f_int) const noexcept {
  const int m = size();
  StateVector z(2 * m);
  z << x, xdot;
  InputVector u(3 * m);
  u << x0, xdot0, f_int;
  const StateVector next = phi_ * z + gamma_ * u;
  x = next.head(m);
  xdot = next.tail(m);
}

}  // namespace impctl
