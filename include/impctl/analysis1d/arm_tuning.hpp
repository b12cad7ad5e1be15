#pragma once
// Tuning the 1-D loops for a real arm (docs/tuning.md, "On a real arm"): along each task axis the
// arm's apparent mass (task_space_inertia.hpp) over a set of configurations is the 1-D plant's
// mass, and the spread of that mass the uncertainty on it.
//
// Per axis, with m_min and m_max the least and the largest apparent mass over the
// configurations, the controller believes their geometric mean m_nom = sqrt(m_min m_max), so its
// relative mass error spans m_nom / m - 1 over them; compounded with a given eps_M range
// [e_lo, e_hi] (the model's own error):
//
//   plant.mass = m_nom,   eps_M in [(1 + e_lo) m_nom / m_max - 1,  (1 + e_hi) m_nom / m_min - 1]
//
// with the damping and stiffness of the given problem kept. The configurations: a region (its
// centre, then seeded draws within +-spread of it, each joint kept in its range) or the samples
// of a run (a scenario's, thinned evenly).

#include <cstdint>
#include <string>
#include <vector>

#include "impctl/analysis1d/tuner.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/robot/task_space_inertia.hpp"

namespace impctl::analysis1d {

/// A region of an arm's configurations: `centre`, and `samples - 1` seeded draws, each joint
/// uniformly within +-spread of the centre's and clamped to its range.
struct ArmRegion {
  JointVector centre;
  double spread = 0.3;  ///< [rad or m]
  int samples = 200;
  std::uint64_t seed = 20031590685ULL;
};

/// spread in [0, 10], samples in [1, 100000]; fields prefix + "spread", prefix + "samples"
ParamErrors validate(const ArmRegion& region, const std::string& prefix = "--");

/// The region's configurations, the centre first; the same for the same region (seeded).
/// Precondition: validate(region) is empty and the centre has model's joint count.
std::vector<JointVector> region_configurations(const RobotModel& model, const ArmRegion& region);

/// `want` of `all`, evenly: the first, the last and want - 2 between (all, when want >= its size).
std::vector<JointVector> evenly_thinned(const std::vector<JointVector>& all, std::size_t want);

/// The apparent mass along one task axis over configurations (apparent_mass, at rest).
ApparentMassRange apparent_mass_range(const RobotModel& model, const std::vector<JointVector>& configurations,
                                      TaskAxis axis);

/// One task axis of an arm as a 1-D tuning problem, and its designs once tuned.
struct ArmAxisTuning {
  TaskAxis axis = TaskAxis::kX;
  ApparentMassRange mass;   ///< over the configurations
  Params params;            ///< the given problem with plant.mass = m_nom
  TuneSettings settings;    ///< the given settings with eps_M compounded (above)
  std::vector<Design> designs;     ///< one per method asked, once tuned
  std::vector<ParetoPoint> front;  ///< when asked
};

/// The problem of each axis (above). An axis the arm cannot move along anywhere in the
/// configurations gets an error naming prefix + "axis"; `where` says where they are ("within
/// +-0.3 of q = [...]"). Axes wider than one, or than the arm's joints, are refused the same way.
std::vector<ArmAxisTuning> arm_axis_problems(const RobotModel& model, const std::vector<JointVector>& configurations,
                                             const std::vector<TaskAxis>& axes, const Params& problem,
                                             const TuneSettings& settings, const std::string& where,
                                             ParamErrors& errors, const std::string& prefix = "--");

/// The most accurate robust design of each method (tune), and the Pareto front over `factors`
/// (none when empty). Preconditions: validate(p), validate(s) empty; factors ascending, each in
/// (0, pareto_limit(s.box)).
struct TuneResult {
  std::vector<Design> designs;
  std::vector<ParetoPoint> front;
};
TuneResult tune_methods(const Params& p, const TuneSettings& s, const std::vector<Method>& methods,
                        const std::vector<double>& factors = {});

/// The largest factor by which the box may be scaled about its centre with eps_M's lower end
/// above -1 (the estimated mass positive): (c + 1) / h for eps_M's centre c and half-width h
/// (infinite when h = 0).
double pareto_limit(const UncertaintyBox& box);

/// `count` factors evenly up to `largest`: largest k / count, k = 1..count
std::vector<double> pareto_factors(int count, double largest);

}  // namespace impctl::analysis1d
