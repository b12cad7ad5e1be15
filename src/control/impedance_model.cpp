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

ParamErrors ImpedanceParams::validate(const std::string& prefix, const TaskAxes& axes) const {
  ParamErrors errors = validate(prefix, axes.size());
  ParamChecker check(errors);
  const Eigen::Matrix3d& r = compliance_rotation;
  const bool rotation = r.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
                        r.determinant() > 0.0;
  if (!rotation) {
    check.fail(prefix + "compliance_frame", "a matrix that is not a rotation", "must be a rotation (orthonormal, det +1)");
  } else if (!r.isIdentity(0.0)) {
    int translational = 0;
    for (int i = 0; i < axes.size(); ++i) translational += axes.row(i) < 3 ? 1 : 0;
    if (translational != 3) {
      check.fail(prefix + "compliance_frame", "a rotation other than the identity",
                 "needs a task with x, y and z (the task is " + axes.to_string() + ")");
    }
  }
  return errors;
}

namespace {

// T X T^T with T = diag(R_WC, R_WC) on the task's coordinates (its rows of V_WE)
TaskMatrix to_world(const TaskAxes& axes, const Eigen::Matrix3d& r_wc, const TaskMatrix& x_c) {
  const int m = axes.size();
  TaskMatrix t = TaskMatrix::Zero(m, m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      if (axes.row(i) / 3 == axes.row(j) / 3) t(i, j) = r_wc(axes.row(i) % 3, axes.row(j) % 3);
    }
  }
  return t * x_c * t.transpose();
}

}  // namespace

ImpedanceModel::ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme,
                               const TaskAxes& axes)
    : ImpedanceModel(params, step, scheme, std::optional<TaskAxes>(axes)) {}

ImpedanceModel::ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme)
    : ImpedanceModel(params, step, scheme, std::optional<TaskAxes>()) {}

ImpedanceModel::ImpedanceModel(const ImpedanceParams& params, double step, IntegrationScheme scheme,
                               std::optional<TaskAxes> axes)
    : params_(params), step_(step), scheme_(scheme), axes_(axes) {
  const int m = params.size();
  if (axes_) {
    if (const ParamErrors e = params.validate("impedance.", *axes_); !e.empty()) {
      throw std::invalid_argument("ImpedanceModel: " + e.front().message());
    }
    mass_W_ = to_world(*axes_, params.compliance_rotation, params.mass);
    damping_W_ = to_world(*axes_, params.compliance_rotation, params.damping);
    stiffness_W_ = to_world(*axes_, params.compliance_rotation, params.stiffness);
  } else {
    if (!params.compliance_rotation.isIdentity(0.0)) {
      throw std::invalid_argument("ImpedanceModel: a compliance frame needs the task's axes");
    }
    mass_W_ = params.mass;
    damping_W_ = params.damping;
    stiffness_W_ = params.stiffness;
  }
  mass_inverse_ = mass_W_.llt().solve(TaskMatrix::Identity(m, m));
  const TaskMatrix kx = -mass_inverse_ * stiffness_W_;
  const TaskMatrix kv = -mass_inverse_ * damping_W_;
  const TaskMatrix& k = stiffness_W_;
  const TaskMatrix& b = damping_W_;
  if (m < 1 || m > 6) {
    throw std::invalid_argument("ImpedanceModel: a task of " + std::to_string(m) + " coordinates; 1 to 6");
  }
  // u = [x_0; xdot_0; F_int]:  xddot = kx x + kv xdot + M^-1 [K, B, -I] u
  Eigen::MatrixXd ku(m, 3 * m);
  ku << mass_inverse_ * k, mass_inverse_ * b, -mass_inverse_;
  const DiscreteStep map = discretize_second_order(kx, kv, ku, step, scheme);
  phi_ = map.phi;
  gamma_ = map.gamma;
}

void ImpedanceModel::step(TaskVector& x, TaskVector& xdot, const TaskVector& x0, const TaskVector& xdot0,
                          const TaskVector& f_int) const noexcept {
  const int m = size();
  if (on_se3()) {
    // in the chart at x: z = 0 now, x_0 at x_0 (-) x; then x <- x (+) z
    StateVector z(2 * m);
    z << TaskVector::Zero(m), xdot;
    InputVector u(3 * m);
    u << axes_->difference(x0, x), xdot0, f_int;
    const StateVector next = phi_ * z + gamma_ * u;
    x = axes_->retract(x, next.head(m));
    xdot = next.tail(m);
    return;
  }
  StateVector z(2 * m);
  z << x, xdot;
  InputVector u(3 * m);
  u << x0, xdot0, f_int;
  const StateVector next = phi_ * z + gamma_ * u;
  x = next.head(m);
  xdot = next.tail(m);
}

}  // namespace impctl
