#pragma once
// What watches a run sample by sample, and how a caller steers a run from outside it.
//
// A simulation keeps no samples unless asked (RunOptions::keep_samples): the metrics are an
// observer of each sample (RunMetricsAccumulator), and a caller that wants the time series
// without holding it (a CSV written as the run goes) adds its own observer. A run's memory is
// then constant, whatever its duration.

#include <atomic>
#include <cstdint>

#include "impctl/sim/simulation_sample.hpp"

namespace impctl {

class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  /// each control instant's sample, in order; the reference is valid during the call only
  virtual void on_sample(const SimulationSample& sample) = 0;
};

struct RunOptions {
  bool keep_samples = true;            ///< SimulationResult::samples holds every sample
  SampleObserver* observer = nullptr;  ///< called at every sample (not owned; may be null)
  /// checked at every control instant: once true, the run stops where it is (its metrics are of
  /// the samples so far, status "stopped") (not owned; may be null)
  const std::atomic<bool>* stop = nullptr;
  /// incremented by the plant steps taken, every control instant, for a progress display (not
  /// owned; may be null; relaxed order)
  std::atomic<std::int64_t>* plant_steps_done = nullptr;
};

}  // namespace impctl
