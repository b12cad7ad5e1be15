#pragma once
// What decides the verdict of a contact run (Figs. 5-9): the impedance error, contact losses,
// time out of contact, peak and steady force; and what the guards did.
//
// Every metric is a function of the samples alone, taken at the control instants t_k = k dt:
// what happens between two samples is not seen (a bounce shorter than a period that starts and
// ends between samples is no loss). An "inside phase" is a maximal run of samples with x_0
// inside the wall (x0_inside); it is completed when a sample with x_0 outside follows it.
//
//   rms_impedance_error   sqrt(mean_k |x_k - x_model,k|^2), over every sample
//   peak_impedance_error  max_k |x_k - x_model,k|
//   contact_losses        samples k inside a phase with in_contact[k-1] and !in_contact[k], after
//                         the phase's first contact; a loss in the sample where x_0 leaves the
//                         wall is no loss (x_0 itself pulls the robot out)
//   time_out_of_contact   dt times the samples inside a phase, after its first contact, out of
//                         contact (contact never made in a phase: 0)
//   peak_force            max_k |F_int,k|
//   steady_force          mean |F_int| over the last floor(n/4) samples of each completed inside
//                         phase of n samples (an unfinished phase, as when a run diverges
//                         midway, does not count; none completed: 0)
//   model_*               the same for the ideal reference (model_in_contact, force_model)

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "impctl/sim/simulation_sample.hpp"

namespace impctl {

struct RunMetrics {
  double rms_impedance_error = 0.0;   ///< RMS over samples of |x - x_model| [m]
  double peak_impedance_error = 0.0;  ///< [m]
  int contact_losses = 0;             ///< contact -> free transitions while x_0 is inside the wall
  double time_out_of_contact = 0.0;   ///< while x_0 is inside, after the phase's first contact [s]
  double peak_force = 0.0;            ///< max |F_int| [N]
  double steady_force = 0.0;          ///< mean |F_int| over the last quarter of the inside phases [N]
  double model_peak_force = 0.0;      ///< the same for the ideal reference [N]
  double model_steady_force = 0.0;    ///< [N]
  int model_contact_losses = 0;
  bool diverged = false;
  double diverged_at = 0.0;           ///< [s], if diverged
  std::string status = "ok";          ///< "ok" or why the run stopped early
  // the guards (all zero for an unguarded controller)
  std::string fault = "none";         ///< the first fault a guard latched (fault_name)
  double fault_at = 0.0;              ///< [s], the sample at which it latched, if any
  int held_cycles = 0;                ///< samples whose torque was the guard's hold
  int torque_limited_cycles = 0;      ///< samples where a torque limit acted on some joint
  int rate_limited_cycles = 0;        ///< samples where the torque-rate limit acted
  double peak_torque = 0.0;           ///< max |tau_i| applied [N m]
  double peak_torque_rate = 0.0;      ///< max |tau_i(k) - tau_i(k-1)| / dt applied [N m/s]
  int near_singular_cycles = 0;       ///< samples whose J^-1 was damped (damped_inverse.hpp)
  double min_jacobian_sigma = 0.0;    ///< smallest sigma_min of the inverted Jacobian [m]
};

/// The metrics of `samples`, taken every `control_period` [s]. `m` carries what the run itself
/// knows (diverged, diverged_at, status); the rest is computed here.
inline RunMetrics run_metrics(const std::vector<SimulationSample>& samples, double control_period, RunMetrics m = {}) {
  if (samples.empty()) return m;
  double sum_sq = 0.0;
  // contact bookkeeping per inside phase (x_0 inside the wall)
  bool robot_touched = false, model_touched = false;
  bool prev_robot = false, prev_model = false;
  std::vector<std::size_t> phase_ends;  // the first sample after each completed inside phase
  bool sigma_seen = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const double e = (s.x - s.x_model).norm();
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
    m.torque_limited_cycles += s.guard.torque_limited != 0 ? 1 : 0;
    m.rate_limited_cycles += s.guard.rate_limited != 0 ? 1 : 0;
    m.peak_torque = std::max(m.peak_torque, s.tau.cwiseAbs().maxCoeff());
    if (i > 0) {
      const double rate = (s.tau - samples[i - 1].tau).cwiseAbs().maxCoeff() / control_period;
      m.peak_torque_rate = std::max(m.peak_torque_rate, rate);
    }
  }
  m.rms_impedance_error = std::sqrt(sum_sq / static_cast<double>(samples.size()));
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
