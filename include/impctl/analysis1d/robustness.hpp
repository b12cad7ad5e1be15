#pragma once
// Robustness: the interval of model errors over which a closed loop stays stable.
//
// Errors move along a line through the configured errors e (Params::errors):
//   eps(t) = e + t d,   d = (d_M, d_B, d_K).
// The model's pair does not depend on eps, so stability is that of the controller pair,
//   s^2 + a1(t) s + a0(t),  a1 = (1 + eps_M) a1_0 - (B_p/M_p) eps_B,  a0 = (1 + eps_M) a0_0 - (K_p/M_p) eps_K
// (closed_forms.hpp), which is stable iff a1 > 0 and a0 > 0 (Routh-Hurwitz). Both are affine in
// t, so the stable set is one interval: the closed form below. A second implementation finds the
// same interval by scanning and bisecting the numerical eigenvalues of the composed loop, to a
// tolerance (1e-9 by default).
//
// The estimated mass must stay positive (eps_M > -1): that is the domain, not a stability limit.

#include <functional>

#include "impctl/analysis1d/params.hpp"
#include "impctl/method.hpp"

namespace impctl::analysis1d {

enum class ErrorAxis { kMass, kDamping, kStiffness };

/// "eps_M", "eps_B", "eps_K"
const char* error_axis_key(ErrorAxis axis);

struct RobustnessSettings {
  double range_lower = -5.0;  ///< search range of each error (for eps_M also > -1)
  double range_upper = 5.0;
  double tolerance = 1e-9;    ///< bisection tolerance on the error
  int scan_points = 2001;     ///< grid points over the range before bisection
  /// Optional line eps(t) = eps_config + t d to report besides the three axes; t is searched over
  /// the same range. Not used unless has_direction.
  bool has_direction = false;
  ModelErrors direction;
};

ParamErrors validate(const RobustnessSettings& s);

/// Why an interval ends where it does.
enum class IntervalEnd {
  kStabilityLost,  ///< a pole reaches the imaginary axis there (excluded)
  kSearchRange,    ///< the search range ends there (included)
  kDomain,         ///< the estimated mass reaches zero there, eps_M = -1 (excluded)
};

/// "stability_lost", "search_range", "domain"
const char* interval_end_key(IntervalEnd end);

/// An interval of t (or of one error, for the per-axis functions).
struct StableInterval {
  bool nominal_stable = false;  ///< stable at t = 0; if false the interval is empty (NaN ends)
  double lower = 0.0;
  double upper = 0.0;
  IntervalEnd lower_end = IntervalEnd::kSearchRange;
  IntervalEnd upper_end = IntervalEnd::kSearchRange;
};

/// Not stable at t = 0: nominal_stable false, NaN ends.
StableInterval empty_stable_interval();

/// base + t d
ModelErrors along(const ModelErrors& base, const ModelErrors& d, double t);

/// The part of [t_lower, t_upper] where the estimated mass stays positive, 1 + eps_M(t) > 0; an
/// end is open where that condition, not the range, cuts it.
struct ErrorDomain {
  double lower = 0.0;
  double upper = 0.0;
  bool lower_open = false;
  bool upper_open = false;
};
ErrorDomain error_domain(const ModelErrors& base, const ModelErrors& d, double t_lower, double t_upper);

/// Scan and bisection of any stability test along eps = base + t d over [t_lower, t_upper]: walks
/// from t = 0 outwards in steps of (t_upper - t_lower) / (scan_points - 1) to the first unstable
/// point, then bisects to `tolerance`. An open (domain) end is never evaluated.
StableInterval stable_interval_search(const ModelErrors& base, const ModelErrors& d, double t_lower, double t_upper,
                                      double tolerance, int scan_points,
                                      const std::function<bool(const ModelErrors&)>& stable_at);

/// Closed form, over t in [t_lower, t_upper].
StableInterval stable_interval_closed_form(const Params& p, Method method, const ModelErrors& direction,
                                           double t_lower, double t_upper);

/// Scan and bisection on the numerical eigenvalues of compose_closed_loop(), over t in [t_lower, t_upper].
StableInterval stable_interval_bisection(const Params& p, Method method, const ModelErrors& direction,
                                         double t_lower, double t_upper, double tolerance, int scan_points);

/// One error varied, the other two held at their configured values; ends in units of that error,
/// searched over settings' range. Closed form.
StableInterval stable_interval(const Params& p, Method method, ErrorAxis axis, const RobustnessSettings& settings);

/// Same, by bisection.
StableInterval stable_interval_numeric(const Params& p, Method method, ErrorAxis axis,
                                       const RobustnessSettings& settings);

}  // namespace impctl::analysis1d
