#include "impctl/analysis1d/closed_loop.hpp"

namespace impctl::analysis1d {

namespace {
LinearForm unit(int index) {
  LinearForm f = LinearForm::Zero();
  f(index) = 1.0;
  return f;
}

// IM-IC: the instantaneous model started at the measured plant state, one step ahead.
// Returns the predicted [x_im; xdot_im](t + Delta t) as two linear forms in W.
Eigen::Matrix<double, 2, 7> instantaneous_model_prediction(const Params& p) {
  const MassSpringDamper& m = p.impedance;
  // Eq. 16 as xddot = kx x + kv xdot + ku [x_0, xdot_0, F_int]
  const Eigen::Matrix<double, 1, 1> kx{-m.stiffness / m.mass};
  const Eigen::Matrix<double, 1, 1> kv{-m.damping / m.mass};
  const Eigen::Matrix<double, 1, 3> ku{m.stiffness / m.mass, m.damping / m.mass, -1.0 / m.mass};
  const DiscreteStep step = discretize_second_order(kx, kv, ku, p.im_step, p.im_predictor);

  // initial state: the measured plant (x_im(t) = x_p, xdot_im(t) = xdot_p); input: V
  Eigen::Matrix<double, 2, 7> start = Eigen::Matrix<double, 2, 7>::Zero();
  start(0, kXp) = 1.0;
  start(1, kVp) = 1.0;
  Eigen::Matrix<double, 3, 7> input = Eigen::Matrix<double, 3, 7>::Zero();
  input(0, kX0) = 1.0;
  input(1, kV0) = 1.0;
  input(2, kF) = 1.0;
  return step.phi * start + step.gamma * input;
}
}  // namespace

LinearForm model_acceleration(const MassSpringDamper& m) {
  // xddot_m = [K_m (x_0 - x_m) + B_m (xdot_0 - xdot_m) - F_int] / M_m
  return (m.stiffness * (unit(kX0) - unit(kXm)) + m.damping * (unit(kV0) - unit(kVm)) - unit(kF)) / m.mass;
}

LinearForm acceleration_command(const Params& p, Method method) {
  const MassSpringDamper& m = p.impedance;
  switch (method) {
    case Method::kDynamicsBased: {
      // a_cmd = [K_m (x_0 - x_p) + B_m (xdot_0 - xdot_p) - F_int] / M_m
      return (m.stiffness * (unit(kX0) - unit(kXp)) + m.damping * (unit(kV0) - unit(kVp)) - unit(kF)) / m.mass;
    }
    case Method::kPositionBased: {
      // a_cmd = xddot_m + D_PB (xdot_m - xdot_p) + P_PB (x_m - x_p)
      return model_acceleration(m) + p.pb.d_gain * (unit(kVm) - unit(kVp)) + p.pb.p_gain * (unit(kXm) - unit(kXp));
    }
    case Method::kInstantaneousModel: {
      // x_im, xdot_im at t + Delta t (Eq. 17), then xddot_im from Eq. 16 at that state (Eq. 18)
      const Eigen::Matrix<double, 2, 7> predicted = instantaneous_model_prediction(p);
      const LinearForm x_im = predicted.row(0);
      const LinearForm v_im = predicted.row(1);
      const LinearForm a_im = (m.stiffness * (unit(kX0) - x_im) + m.damping * (unit(kV0) - v_im) - unit(kF)) / m.mass;
      // a_cmd = xddot_im + D_IM (xdot_im - xdot_p) + P_IM (x_im - x_p)
      return a_im + p.im.d_gain * (v_im - unit(kVp)) + p.im.p_gain * (x_im - unit(kXp));
    }
  }
  return LinearForm::Zero();
}

ClosedLoop compose_closed_loop(const Params& p, Method method, const ModelErrors& errors) {
  const MassSpringDamper hat = estimated_plant(p.plant, errors);
  const LinearForm a_cmd = acceleration_command(p, method);

  // U = -K_hat x_p - B_hat xdot_p - M_hat a_cmd - F_int          (Eqs. 8, 21)
  const LinearForm u = -hat.stiffness * unit(kXp) - hat.damping * unit(kVp) - hat.mass * a_cmd - unit(kF);
  // M_p xddot_p = -B_p xdot_p - K_p x_p - F_int - U               (Eq. 6, x_0,p = 0)
  const LinearForm plant_acc = (-p.plant.damping * unit(kVp) - p.plant.stiffness * unit(kXp) - unit(kF) - u) / p.plant.mass;
  const LinearForm model_acc = model_acceleration(p.impedance);

  Eigen::Matrix<double, 4, 7> rows;
  rows.row(0) = unit(kVm);  // d/dt x_m = xdot_m
  rows.row(1) = unit(kVp);  // d/dt x_p = xdot_p
  rows.row(2) = model_acc;
  rows.row(3) = plant_acc;

  ClosedLoop loop;
  loop.a = rows.leftCols<4>();
  loop.b = rows.rightCols<3>();
  return loop;
}

ClosedLoop compose_closed_loop(const Params& p, Method method) { return compose_closed_loop(p, method, p.errors); }

}  // namespace impctl::analysis1d
