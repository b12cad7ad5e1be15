#include "impctl/sim/ideal_impedance.hpp"

namespace impctl {

IdealImpedance::IdealImpedance(const TaskAxes& axes, const Wall& wall, const ImpedanceParams& impedance,
                               const VirtualTrajectory& trajectory, double step)
    : axes_(axes), wall_(wall), impedance_(impedance, step, IntegrationScheme::kExact, axes), trajectory_(trajectory) {}

IdealImpedanceState IdealImpedance::start(const Eigen::Isometry3d& X_WE) const {
  IdealImpedanceState s;
  s.x = axes_.coordinates(X_WE);
  s.xdot = TaskVector::Zero(axes_.size());
  s.p_rest_WE = X_WE.translation();
  return s;
}

TaskVector IdealImpedance::external(double t) const noexcept {
  return profile_ ? profile_->at(t) : TaskVector(TaskVector::Zero(axes_.size()));
}

// the wall acts at the reference's position in W (the rest position with the task's coordinates
// replaced) with its velocity's translational part in W
TaskVector IdealImpedance::wall_force(const TaskVector& x, const TaskVector& xdot,
                                      const Eigen::Vector3d& p_rest_WE) const noexcept {
  SpatialVector w = SpatialVector::Zero();
  w.head<3>() = wall_.force(axes_.position(x, p_rest_WE), axes_.position(xdot, Eigen::Vector3d::Zero()));
  return axes_.select(w);
}

TaskVector IdealImpedance::force(const IdealImpedanceState& s, double t) const noexcept {
  return wall_force(s.x, s.xdot, s.p_rest_WE) + external(t);
}

bool IdealImpedance::in_contact(const IdealImpedanceState& s) const noexcept {
  return wall_.in_contact(axes_.position(s.x, s.p_rest_WE));
}

double IdealImpedance::x0_depth(double t, const Eigen::Vector3d& p_rest_WE) const noexcept {
  TaskVector x0, xd0;
  trajectory_.sample(t, x0, xd0);
  return wall_.penetration(axes_.position(x0, p_rest_WE));
}

std::vector<InsidePhase> IdealImpedance::inside_phases(const Eigen::Vector3d& p_rest_WE, double control_period,
                                                       long samples) const {
  return impctl::inside_phases(
      samples, [&](long k) { return x0_depth(static_cast<double>(k) * control_period, p_rest_WE); });
}

// M xddot = K (x_0 (-) x) + B (xdot_0 - xdot) - F_wall(x, xdot) - F_ext: RK4 in the chart at x
void IdealImpedance::step(IdealImpedanceState& s, double t) const noexcept {
  const double h = impedance_.step();
  TaskVector x0, xd0;
  trajectory_.sample(t, x0, xd0);  // x_0 held over the step
  const TaskVector f_ext = external(t);
  const TaskVector& x = s.x;
  const TaskVector& xd = s.xdot;
  auto acc = [&](const TaskVector& z, const TaskVector& v) {
    const TaskVector p = axes_.retract(x, z);
    return impedance_.acceleration(p, v, x0, xd0, TaskVector(wall_force(p, v, s.p_rest_WE) + f_ext));
  };
  const TaskVector z1 = TaskVector::Zero(axes_.size());
  const TaskVector a1 = acc(z1, xd);
  const TaskVector z2 = z1 + 0.5 * h * xd, v2 = xd + 0.5 * h * a1;
  const TaskVector a2 = acc(z2, v2);
  const TaskVector z3 = z1 + 0.5 * h * v2, v3 = xd + 0.5 * h * a2;
  const TaskVector a3 = acc(z3, v3);
  const TaskVector z4 = z1 + h * v3, v4 = xd + h * a3;
  const TaskVector a4 = acc(z4, v4);
  const TaskVector x_next = axes_.retract(x, TaskVector(h / 6.0 * (xd + 2.0 * v2 + 2.0 * v3 + v4)));
  s.xdot += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  s.x = x_next;
}

}  // namespace impctl
