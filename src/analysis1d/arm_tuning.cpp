#include "impctl/analysis1d/arm_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace impctl::analysis1d {

ParamErrors validate(const ArmRegion& region, const std::string& prefix) {
  ParamErrors errors;
  if (!(std::isfinite(region.spread) && region.spread >= 0.0 && region.spread <= 10.0)) {
    errors.push_back({prefix + "spread", format_number(region.spread), "must be in [0, 10] [rad or m]"});
  }
  if (region.samples < 1 || region.samples > 100000) {
    errors.push_back({prefix + "samples", std::to_string(region.samples), "must be an integer in [1, 100000]"});
  }
  return errors;
}

std::vector<JointVector> region_configurations(const RobotModel& model, const ArmRegion& region) {
  std::mt19937_64 rng(region.seed);
  std::uniform_real_distribution<double> draw(-region.spread, region.spread);
  std::vector<JointVector> out;
  out.reserve(static_cast<std::size_t>(region.samples));
  for (int k = 0; k < region.samples; ++k) {
    JointVector q = region.centre;
    if (k > 0) {
      for (int i = 0; i < q.size(); ++i) {
        const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
        q(i) = std::clamp(q(i) + draw(rng), j.position_min, j.position_max);
      }
    }
    out.push_back(q);
  }
  return out;
}

std::vector<JointVector> evenly_thinned(const std::vector<JointVector>& all, std::size_t want) {
  const std::size_t n = all.size();
  if (want >= n) return all;
  std::vector<JointVector> out;
  out.reserve(want);
  for (std::size_t k = 0; k < want; ++k) out.push_back(all[want == 1 ? 0 : k * (n - 1) / (want - 1)]);
  return out;
}

ApparentMassRange apparent_mass_range(const RobotModel& model, const std::vector<JointVector>& configurations,
                                      TaskAxis axis) {
  ApparentMassRange range;
  RobotData d = model.make_data();
  const JointVector at_rest = JointVector::Zero(model.joint_count());
  const SpatialVector e = axis_direction(axis);
  for (const JointVector& q : configurations) {
    model.compute(q, at_rest, d);
    range.add(apparent_mass(d, e));
  }
  return range;
}

std::vector<ArmAxisTuning> arm_axis_problems(const RobotModel& model, const std::vector<JointVector>& configurations,
                                             const std::vector<TaskAxis>& axes, const Params& problem,
                                             const TuneSettings& settings, const std::string& where,
                                             ParamErrors& errors, const std::string& prefix) {
  std::vector<ArmAxisTuning> out;
  for (TaskAxis axis : axes) {
    ArmAxisTuning a;
    a.axis = axis;
    a.mass = apparent_mass_range(model, configurations, axis);
    if (a.mass.count == 0) {
      errors.push_back({prefix + "axis", task_axis_name(axis), "the arm cannot move along it anywhere " + where + " (singular)"});
      continue;
    }
    // plant.mass = m_nom; eps_M in [(1 + e_lo) m_nom / m_max - 1, (1 + e_hi) m_nom / m_min - 1]
    const double nominal = a.mass.extremes_geometric_mean();
    a.params = problem;
    a.params.plant.mass = nominal;
    a.settings = settings;
    a.settings.box.eps_m = {(1.0 + settings.box.eps_m.lower) * nominal / a.mass.max - 1.0,
                            (1.0 + settings.box.eps_m.upper) * nominal / a.mass.min - 1.0};
    out.push_back(a);
  }
  return out;
}

TuneResult tune_methods(const Params& p, const TuneSettings& s, const std::vector<Method>& methods,
                        const std::vector<double>& factors) {
  TuneResult r;
  for (Method m : methods) r.designs.push_back(tune(p, m, s));
  if (!factors.empty()) r.front = pareto_front(p, s, factors);
  return r;
}

double pareto_limit(const UncertaintyBox& box) {
  const double centre = 0.5 * (box.eps_m.lower + box.eps_m.upper), half = 0.5 * (box.eps_m.upper - box.eps_m.lower);
  return half > 0.0 ? (centre + 1.0) / half : std::numeric_limits<double>::infinity();
}

std::vector<double> pareto_factors(int count, double largest) {
  std::vector<double> factors;
  for (int k = 1; k <= count; ++k) factors.push_back(largest * k / count);
  return factors;
}

}  // namespace impctl::analysis1d
