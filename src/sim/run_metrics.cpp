#include "impctl/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace impctl {

RunMetrics run_metrics(const std::vector<SimulationSample>& samples, double control_period, RunMetrics m,
                       const TaskAxes* axes) {
  if (samples.empty()) return m;
  double sum_sq = 0.0, sum_sq_rotation = 0.0, ik_sum = 0.0;
  // contact bookkeeping per inside phase (x_0 inside the wall)
  bool robot_touched = false, model_touched = false;
  bool prev_robot = false, prev_model = false;
  std::vector<std::size_t> phase_ends;  // the first sample after each completed inside phase
  bool sigma_seen = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    double e = 0.0;
    if (axes != nullptr && axes->has_orientation()) {
      // x (-) x_model: translation [m] and rotation [rad] apart
      const TaskVector d = axes->difference(s.x, s.x_model);
      double translation = 0.0, rotation = 0.0;
      for (int a = 0; a < axes->size(); ++a) (axes->row(a) < 3 ? translation : rotation) += d(a) * d(a);
      e = std::sqrt(translation);
      sum_sq_rotation += rotation;
      m.peak_orientation_error = std::max(m.peak_orientation_error, std::sqrt(rotation));
    } else {
      e = (s.x - s.x_model).norm();
    }
    sum_sq += e * e;
    m.peak_impedance_error = std::max(m.peak_impedance_error, e);
    m.peak_force = std::max(m.peak_force, s.force.norm());
    m.model_peak_force = std::max(m.model_peak_force, s.force_model.norm());
    if (!s.x0_inside) {
      robot_touched = model_touched = false;
      if (i > 0 && samples[i - 1].x0_inside) phase_ends.push_back(i);
    } else {
      if (prev_robot && !s.in_contact && robot_touched) ++m.contact_losses;
      if (prev_model && !s.model_in_contact && model_touched) ++m.model_contact_losses;
      robot_touched |= s.in_contact;
      model_touched |= s.model_in_contact;
      if (robot_touched && !s.in_contact) m.time_out_of_contact += control_period;
    }
    prev_robot = s.in_contact;
    prev_model = s.model_in_contact;
    if (s.guard.fault != Fault::kNone && m.fault == "none") {
      m.fault = fault_name(s.guard.fault);
      m.fault_at = s.t;
    }
    m.held_cycles += s.guard.holding ? 1 : 0;
    m.near_singular_cycles += s.jacobian.status == JacobianStatus::kNearSingular ? 1 : 0;
    if (std::isfinite(s.jacobian.sigma_min) && (!sigma_seen || s.jacobian.sigma_min < m.min_jacobian_sigma)) {
      m.min_jacobian_sigma = s.jacobian.sigma_min;
      sigma_seen = true;
    }
    ik_sum += s.ik_iterations;
    m.max_ik_iterations = std::max(m.max_ik_iterations, s.ik_iterations);
    m.ik_failed_cycles += s.ik_status != IkStatus::kOk ? 1 : 0;
    m.torque_limited_cycles += s.guard.torque_limited != 0 ? 1 : 0;
    m.rate_limited_cycles += s.guard.rate_limited != 0 ? 1 : 0;
    m.peak_torque = std::max(m.peak_torque, s.tau.cwiseAbs().maxCoeff());
    if (i > 0) {
      const double rate = (s.tau - samples[i - 1].tau).cwiseAbs().maxCoeff() / control_period;
      m.peak_torque_rate = std::max(m.peak_torque_rate, rate);
    }
  }
  m.rms_impedance_error = std::sqrt(sum_sq / static_cast<double>(samples.size()));
  m.rms_orientation_error = std::sqrt(sum_sq_rotation / static_cast<double>(samples.size()));
  m.mean_ik_iterations = ik_sum / static_cast<double>(samples.size());
  // steady force: the last quarter of each completed inside phase
  double force_sum = 0.0, model_sum = 0.0;
  int count = 0;
  for (std::size_t end : phase_ends) {
    std::size_t start = end;
    while (start > 0 && samples[start - 1].x0_inside) --start;
    for (std::size_t i = end - (end - start) / 4; i < end; ++i) {
      force_sum += samples[i].force.norm();
      model_sum += samples[i].force_model.norm();
      ++count;
    }
  }
  if (count > 0) {
    m.steady_force = force_sum / count;
    m.model_steady_force = model_sum / count;
  }
  return m;
}

}  // namespace impctl
