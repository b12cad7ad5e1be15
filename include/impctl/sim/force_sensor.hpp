#pragma once
// The force measurement: ideal by default; optional Gaussian noise (seeded), a first-order
// low-pass filter and a delay of whole control samples.

#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <numbers>
#include <random>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl {

struct ForceSensorParams {
  double noise_std = 0.0;    ///< [N], per axis
  double cutoff_hz = 0.0;    ///< first-order low-pass; 0: none
  int delay_samples = 0;     ///< whole control periods
  std::uint64_t seed = 1;

  ParamErrors validate(const std::string& prefix = "sensor.") const {
    ParamErrors errors;
    ParamChecker check(errors);
    check.nonnegative(prefix + "noise_std", noise_std, "N");
    check.nonnegative(prefix + "cutoff_hz", cutoff_hz, "Hz");
    if (delay_samples < 0 || delay_samples > 10000) {
      check.fail(prefix + "delay_samples", std::to_string(delay_samples), "must be an integer in [0, 10000]");
    }
    return errors;
  }
};

/// Measures F_int in the task's coordinates (task_axes.hpp), per axis.
class ForceSensor {
 public:
  using Vector = TaskVector;
  ForceSensor(const ForceSensorParams& p, double sample_period)
      : p_(p), rng_(p.seed), alpha_(p.cutoff_hz > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * p.cutoff_hz * sample_period) : 1.0) {}

  /// One sample of the true force; returns the measurement.
  Vector measure(const Vector& f_true) {
    Vector f = f_true;
    if (p_.noise_std > 0.0) {
      for (int i = 0; i < f.size(); ++i) f(i) += p_.noise_std * normal_(rng_);
    }
    filtered_ = first_ ? f : Vector(filtered_ + alpha_ * (f - filtered_));
    first_ = false;
    history_.push_back(filtered_);
    if (static_cast<int>(history_.size()) > p_.delay_samples + 1) history_.pop_front();
    return history_.front();
  }

 private:
  ForceSensorParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double alpha_;
  bool first_ = true;
  Vector filtered_;
  std::deque<Vector> history_;
};

}  // namespace impctl
