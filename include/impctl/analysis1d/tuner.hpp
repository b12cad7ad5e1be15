#pragma once
// Designing for the accuracy/robustness trade-off: for each method, the most accurate design that
// is proven stable over a whole box of model errors (robust_box.hpp).
//
//   PB-IC: its inner loop's P, D;  IM-IC: P, D and the step Delta t;  DB-IC: nothing to choose
//   (stable on the box or not).
//
// Accuracy is nominal performance: the criterion at the configured errors (Params::errors,
// normally zero: the plant the controller is designed for); robustness is over the box. The
// criteria are those of the analysis (accuracy.hpp): the distance of the controller pair from
// the desired impedance's pair [1/s] (in sampled data: of the nearest two s-plane equivalents,
// sampled_loop.hpp), or the RMS [m] of the plant's response against the ideal model's for a
// force step, an x_0 step or an offset.
//
// The search is deterministic: a log-spaced grid over each parameter's range, every grid point's
// accuracy, then in order of accuracy the first grid points with a proof of robustness (the grid's
// optimum and the next two), each refined by a compass search in log space (a move is taken only
// to a more accurate design with a proof), the step halved down to refine_tolerance. The result
// is a local optimum no worse than the grid's best; the grid is what makes it global, to its
// resolution.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "impctl/analysis1d/accuracy.hpp"
#include "impctl/analysis1d/robust_box.hpp"

namespace impctl::analysis1d {

enum class AccuracyCriterion { kEigen, kForceStep, kX0Step, kOffset };

/// "eigen", "force_step", "x0_step", "offset"
std::string_view accuracy_criterion_key(AccuracyCriterion c);
std::optional<AccuracyCriterion> accuracy_criterion_from_key(std::string_view key);

struct ParameterRange {
  double lower = 0.0;
  double upper = 0.0;
};

struct TuneSettings {
  UncertaintyBox box;
  StabilityRequirement requirement;
  AccuracyCriterion accuracy = AccuracyCriterion::kEigen;
  AccuracySettings response;                     ///< the time-domain criteria's responses
  ParameterRange p_gain{1.0, 1e5};               ///< P [1/s^2]
  ParameterRange d_gain{0.1, 1e3};               ///< D [1/s]
  ParameterRange im_step{1e-4, 0.05};            ///< IM-IC's Delta t [s]
  int grid = 51;                                 ///< points per axis; IM-IC's Delta t gets grid / 2 + 1
  double refine_tolerance = 1e-4;                ///< the compass search's last step [decades]
};

/// Fields named as the CLI's options (--range P, --grid, ...) and the box's (--uncertainty eps_M).
ParamErrors validate(const TuneSettings& s);

struct Design {
  Method method = Method::kDynamicsBased;
  bool found = false;         ///< a design with a proof exists in the search space
  InnerLoopGains gains;       ///< PB-IC's or IM-IC's P, D (DB-IC: unused)
  double im_step = 0.0;       ///< IM-IC's Delta t [s]
  double accuracy = 0.0;      ///< the criterion at the configured errors (smaller is better)
  BoxProof proof;             ///< for the design returned (for DB-IC: whether it holds)
  double box_factor = 0.0;    ///< the largest scaling of the box about its centre that keeps a proof
  long evaluated = 0;         ///< designs whose robustness was decided
  int grid_points = 0;        ///< grid points whose accuracy was computed
};

/// p with the method's free parameters replaced.
Params with_design(const Params& p, Method method, const InnerLoopGains& gains, double im_step);

/// The criterion for p's own parameters, at p.errors.
double design_accuracy(const Params& p, Method method, const TuneSettings& s);

/// Precondition: validate(s) and validate(p) are empty.
Design tune(const Params& p, Method method, const TuneSettings& s);

struct ParetoPoint {
  double factor = 0.0;        ///< the box scaled about its centre by this
  UncertaintyBox box;
  std::array<Design, 3> designs;  ///< DB-IC, PB-IC, IM-IC
};

/// The best accuracy each method reaches as the box grows (factors ascending, each > 0). Each box
/// is tuned from the largest down, each search also seeded with the next larger box's design
/// (robust on the smaller box too), so a bigger box is never given a more accurate design.
std::vector<ParetoPoint> pareto_front(const Params& p, const TuneSettings& s, const std::vector<double>& factors);

}  // namespace impctl::analysis1d
