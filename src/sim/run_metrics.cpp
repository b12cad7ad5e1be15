#include "impctl/sim/run_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "impctl/param_error.hpp"

namespace impctl {

RunMetricsAccumulator::RunMetricsAccumulator(double control_period, const TaskAxes* axes,
                                             std::vector<InsidePhase> phases)
    : dt_(control_period), axes_(axes), phases_(std::move(phases)) {}

void RunMetricsAccumulator::add(const SimulationSample& s) {
  const long i = count_++;
  RunMetrics& m = m_;
  double e = 0.0;
  if (axes_ != nullptr && axes_->has_orientation()) {
    // x (-) x_ideal: translation [m] and rotation [rad] apart
    const TaskVector d = axes_->difference(s.x, s.x_ideal);
    double translation = 0.0, rotation = 0.0;
    for (int a = 0; a < axes_->size(); ++a) (axes_->row(a) < 3 ? translation : rotation) += d(a) * d(a);
    e = std::sqrt(translation);
    sum_sq_rotation_ += rotation;
    m.peak_orientation_error = std::max(m.peak_orientation_error, std::sqrt(rotation));
  } else {
    e = (s.x - s.x_ideal).norm();
  }
  sum_sq_ += e * e;
  m.peak_impedance_error = std::max(m.peak_impedance_error, e);
  m.peak_force = std::max(m.peak_force, s.force.norm());
  m.ideal_peak_force = std::max(m.ideal_peak_force, s.force_ideal.norm());
  // where sample i lies: in an inside phase of x_0 (phase_), in its hold
  while (phase_ < phases_.size() && i >= phases_[phase_].end) ++phase_;
  const InsidePhase* phase = phase_ < phases_.size() && i >= phases_[phase_].begin ? &phases_[phase_] : nullptr;
  const bool hold = phase != nullptr && i >= phase->hold_begin && i < phase->hold_end;
  if (phase == nullptr) {
    robot_touched_ = model_touched_ = false;
    phase_losses_ = 0;
    impact_peaked_ = false;
    prev_force_ = 0.0;
  } else {
    // a loss: contact at k-1, none at k, in the hold, after the phase's first contact
    if (hold && prev_robot_ && !s.in_contact && robot_touched_) {
      if (m.contact_losses++ == 0) m.first_contact_loss_at = s.t;
      m.max_phase_contact_losses = std::max(m.max_phase_contact_losses, ++phase_losses_);
    }
    if (hold && prev_model_ && !s.ideal_in_contact && model_touched_) ++m.ideal_contact_losses;
    robot_touched_ |= s.in_contact;
    model_touched_ |= s.ideal_in_contact;
    if (hold && robot_touched_ && !s.in_contact) m.time_out_of_contact += dt_;
    const double f = s.force.norm();
    if (robot_touched_) {
      impact_peaked_ |= f < prev_force_;
      if (impact_peaked_ && hold) {
        m.min_force_after_impact = after_impact_seen_ ? std::min(m.min_force_after_impact, f) : f;
        after_impact_seen_ = true;
      }
    }
    prev_force_ = f;
  }
  if (s.ideal_in_contact) {
    m.ideal_contact_time += dt_;
    // after the robot's first contact of the phase: a late first touch is the impedance error's
    if (hold && robot_touched_ && !s.in_contact) m.time_out_of_ideal_contact += dt_;
  }
  prev_robot_ = s.in_contact;
  prev_model_ = s.ideal_in_contact;
  if (s.guard.fault != Fault::kNone && m.fault == "none") {
    m.fault = fault_name(s.guard.fault);
    m.fault_at = s.t;
  }
  m.held_cycles += s.guard.holding ? 1 : 0;
  m.near_singular_cycles += s.jacobian.status == JacobianStatus::kNearSingular ? 1 : 0;
  if (std::isfinite(s.jacobian.sigma_min) && (!sigma_seen_ || s.jacobian.sigma_min < m.min_jacobian_sigma)) {
    m.min_jacobian_sigma = s.jacobian.sigma_min;
    sigma_seen_ = true;
  }
  ik_sum_ += s.ik_iterations;
  m.max_ik_iterations = std::max(m.max_ik_iterations, s.ik_iterations);
  m.ik_failed_cycles += s.ik_status != IkStatus::kOk ? 1 : 0;
  m.torque_limited_cycles += s.guard.torque_limited != 0 ? 1 : 0;
  m.rate_limited_cycles += s.guard.rate_limited != 0 ? 1 : 0;
  m.peak_torque = std::max(m.peak_torque, s.tau.cwiseAbs().maxCoeff());
  if (i > 0) {
    const double rate = (s.tau - prev_tau_).cwiseAbs().maxCoeff() / dt_;
    m.peak_torque_rate = std::max(m.peak_torque_rate, rate);
  }
  prev_tau_ = s.tau;
  // the steady force: the last floor(n/4) samples of each hold, counted when the hold completes
  if (window_ < phases_.size()) {
    const InsidePhase& p = phases_[window_];
    const long n = p.hold_end - p.hold_begin;
    if (i == p.hold_end) {
      if (pending_) {
        force_sum_ = pending_force_;
        model_sum_ = pending_model_;
        force_count_ = pending_count_;
      }
      pending_ = false;
      ++window_;
    } else if (i >= p.hold_end - n / 4 && i < p.hold_end) {
      if (!pending_) {
        pending_force_ = force_sum_;
        pending_model_ = model_sum_;
        pending_count_ = force_count_;
        pending_ = true;
      }
      pending_force_ += s.force.norm();
      pending_model_ += s.force_ideal.norm();
      ++pending_count_;
    }
  }
}

bool RunMetricsAccumulator::inside_at(long k) const noexcept {
  return std::any_of(phases_.begin(), phases_.end(), [k](const InsidePhase& p) { return k >= p.begin && k < p.end; });
}

RunMetrics RunMetricsAccumulator::finish(RunMetrics known) const {
  if (count_ == 0) return known;
  RunMetrics m = m_;
  m.diverged = known.diverged;
  m.diverged_at = known.diverged_at;
  m.status = known.status;
  const double n = static_cast<double>(count_);
  m.rms_impedance_error = std::sqrt(sum_sq_ / n);
  m.rms_orientation_error = std::sqrt(sum_sq_rotation_ / n);
  m.mean_ik_iterations = ik_sum_ / n;
  if (force_count_ > 0) {
    m.steady_force = force_sum_ / static_cast<double>(force_count_);
    m.ideal_steady_force = model_sum_ / static_cast<double>(force_count_);
  }
  return m;
}

void settle_status(RunMetrics& m, double max_error, double max_orientation_error) {
  if (m.status != "ok") return;
  if (m.fault != "none") {
    m.status = "fault: " + m.fault + " at " + format_number(m.fault_at) + " s";
  } else if (!(m.peak_impedance_error <= max_error)) {
    m.status = "far from the model: peak error " + format_number(m.peak_impedance_error) +
               " m above simulation.max_model_error = " + format_number(max_error) + " m";
  } else if (!(m.peak_orientation_error <= max_orientation_error)) {
    m.status = "far from the model: peak orientation error " + format_number(m.peak_orientation_error) +
               " rad above simulation.max_model_orientation_error = " + format_number(max_orientation_error) + " rad";
  }
}

bool ran_to_the_end(const std::string& status) {
  return status == "ok" || status.rfind("fault: ", 0) == 0 || status.rfind("far from the model", 0) == 0;
}

std::vector<InsidePhase> inside_phases(long samples, const std::function<double(long)>& depth) {
  // the phases [begin, end) and the deepest d_0 of each
  std::vector<InsidePhase> phases;
  std::vector<double> deepest;
  for (long k = 0; k < samples; ++k) {
    const double d = depth(k);
    const bool inside = d > 0.0;
    if (inside && (phases.empty() || phases.back().end != k)) {
      phases.push_back({k, k + 1, 0, 0});
      deepest.push_back(d);
    } else if (inside) {
      phases.back().end = k + 1;
      deepest.back() = std::max(deepest.back(), d);
    }
  }
  // each hold: from the first to the last sample within kHoldTolerance of its phase's deepest
  for (std::size_t i = 0; i < phases.size(); ++i) {
    InsidePhase& p = phases[i];
    p.hold_begin = -1;
    for (long k = p.begin; k < p.end; ++k) {
      if (!(depth(k) >= deepest[i] - kHoldTolerance)) continue;
      if (p.hold_begin < 0) p.hold_begin = k;
      p.hold_end = k + 1;
    }
  }
  return phases;
}

std::vector<InsidePhase> inside_phases(const std::vector<SimulationSample>& samples) {
  return inside_phases(static_cast<long>(samples.size()),
                       [&samples](long k) { return samples[static_cast<std::size_t>(k)].x0_depth; });
}

RunMetrics run_metrics(const std::vector<SimulationSample>& samples, double control_period, RunMetrics m,
                       const TaskAxes* axes) {
  RunMetricsAccumulator acc(control_period, axes, inside_phases(samples));
  for (const auto& s : samples) acc.add(s);
  return acc.finish(m);
}

}  // namespace impctl
