#include "impctl/analysis1d/robustness.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/analysis1d/closed_loop.hpp"

namespace impctl::analysis1d {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ModelErrors unit_direction(ErrorAxis axis) {
  ModelErrors d;
  switch (axis) {
    case ErrorAxis::kMass: d.eps_m = 1.0; break;
    case ErrorAxis::kDamping: d.eps_b = 1.0; break;
    case ErrorAxis::kStiffness: d.eps_k = 1.0; break;
  }
  return d;
}

double component(const ModelErrors& e, ErrorAxis axis) {
  switch (axis) {
    case ErrorAxis::kMass: return e.eps_m;
    case ErrorAxis::kDamping: return e.eps_b;
    case ErrorAxis::kStiffness: return e.eps_k;
  }
  return 0.0;
}

IntervalEnd range_or_domain(bool open) { return open ? IntervalEnd::kDomain : IntervalEnd::kSearchRange; }

// the controller pair of the composed loop, by a general eigensolver on the plant block
double controller_max_real(const Params& p, Method method, const ModelErrors& errors) {
  const ClosedLoop loop = compose_closed_loop(p, method, errors);
  Eigen::Matrix2d block;
  block << loop.a(kXp, kXp), loop.a(kXp, kVp), loop.a(kVp, kXp), loop.a(kVp, kVp);
  const Eigen::Vector2cd values = Eigen::EigenSolver<Eigen::Matrix2d>(block, false).eigenvalues();
  return std::max(values(0).real(), values(1).real());
}
}  // namespace

StableInterval empty_stable_interval() {
  return StableInterval{false, kNaN, kNaN, IntervalEnd::kStabilityLost, IntervalEnd::kStabilityLost};
}

ModelErrors along(const ModelErrors& base, const ModelErrors& d, double t) {
  return ModelErrors{base.eps_m + t * d.eps_m, base.eps_b + t * d.eps_b, base.eps_k + t * d.eps_k};
}

ErrorDomain error_domain(const ModelErrors& base, const ModelErrors& d, double t_lower, double t_upper) {
  ErrorDomain dom{t_lower, t_upper, false, false};
  // 1 + eps_M(t) = (1 + base.eps_m) + t d_M > 0
  const double p0 = 1.0 + base.eps_m;
  if (d.eps_m > 0.0) {
    const double t = -p0 / d.eps_m;
    if (t >= dom.lower) dom = {t, dom.upper, true, dom.upper_open};
  } else if (d.eps_m < 0.0) {
    const double t = -p0 / d.eps_m;
    if (t <= dom.upper) dom = {dom.lower, t, dom.lower_open, true};
  }
  return dom;
}

const char* interval_end_key(IntervalEnd end) {
  switch (end) {
    case IntervalEnd::kStabilityLost: return "stability_lost";
    case IntervalEnd::kSearchRange: return "search_range";
    case IntervalEnd::kDomain: return "domain";
  }
  return "?";
}

const char* error_axis_key(ErrorAxis axis) {
  switch (axis) {
    case ErrorAxis::kMass: return "eps_M";
    case ErrorAxis::kDamping: return "eps_B";
    case ErrorAxis::kStiffness: return "eps_K";
  }
  return "?";
}

ParamErrors validate(const RobustnessSettings& s) {
  ParamErrors errors;
  ParamChecker check(errors);
  const bool lo = check.finite("robustness.range", s.range_lower);
  const bool hi = check.finite("robustness.range", s.range_upper);
  if (lo && hi && !(s.range_lower < s.range_upper)) {
    std::string shown = "[";
    shown.append(format_number(s.range_lower)).append(", ").append(format_number(s.range_upper)).append("]");
    check.fail("robustness.range", shown, "must be [lower, upper] with lower < upper");
  }
  check.positive("robustness.tolerance", s.tolerance);
  if (s.has_direction) {
    const bool finite = check.finite("robustness.direction", s.direction.eps_m) &&
                        check.finite("robustness.direction", s.direction.eps_b) &&
                        check.finite("robustness.direction", s.direction.eps_k);
    if (finite && s.direction.eps_m == 0.0 && s.direction.eps_b == 0.0 && s.direction.eps_k == 0.0) {
      check.fail("robustness.direction", "[0, 0, 0]", "must be a non-zero [d_M, d_B, d_K]");
    }
  }
  if (s.scan_points < 3) {
    check.fail("robustness.scan_points", std::to_string(s.scan_points), "must be an integer >= 3");
  }
  return errors;
}

StableInterval stable_interval_closed_form(const Params& p, Method method, const ModelErrors& d, double t_lower,
                                           double t_upper) {
  const ModelErrors& base = p.errors;
  const ErrorDomain dom = error_domain(base, d, t_lower, t_upper);
  if (!(dom.lower <= 0.0 && 0.0 <= dom.upper)) return empty_stable_interval();
  const CharPoly2 nominal = table1_poly(p, method);
  // a1(t) = a1(base) + t * slope1, a0(t) = a0(base) + t * slope0 (affine, Table 2 generalised)
  const CharPoly2 at0 = table2_poly(nominal, p.plant, base);
  const CharPoly2 at1 = table2_poly(nominal, p.plant, along(base, d, 1.0));
  const double offsets[2] = {at0.a1, at0.a0};
  const double slopes[2] = {at1.a1 - at0.a1, at1.a0 - at0.a0};

  StableInterval out{true, dom.lower, dom.upper, range_or_domain(dom.lower_open), range_or_domain(dom.upper_open)};
  for (int i = 0; i < 2; ++i) {
    if (!(offsets[i] > 0.0)) return empty_stable_interval();  // unstable (or marginal) at t = 0
    if (slopes[i] == 0.0) continue;
    const double root = -offsets[i] / slopes[i];  // coefficient crosses zero here
    if (slopes[i] < 0.0 && root < out.upper) {
      out.upper = root;
      out.upper_end = IntervalEnd::kStabilityLost;
    } else if (slopes[i] > 0.0 && root > out.lower) {
      out.lower = root;
      out.lower_end = IntervalEnd::kStabilityLost;
    }
  }
  return out;
}

StableInterval stable_interval_search(const ModelErrors& base, const ModelErrors& d, double t_lower, double t_upper,
                                      double tolerance, int scan_points,
                                      const std::function<bool(const ModelErrors&)>& stable_at_errors) {
  const ErrorDomain dom = error_domain(base, d, t_lower, t_upper);
  auto stable_at = [&](double t) { return stable_at_errors(along(base, d, t)); };
  if (!(dom.lower <= 0.0 && 0.0 <= dom.upper) || !stable_at(0.0)) return empty_stable_interval();
  const double step = (t_upper - t_lower) / static_cast<double>(scan_points - 1);
  // walk from 0 towards `limit` until unstable, then bisect. An open (domain) end is never
  // evaluated: past the last grid point the walk halves its distance to it down to the tolerance
  auto search = [&](double limit, bool open, double direction, IntervalEnd& end) {
    double inside = 0.0;
    for (;;) {
      double next = inside + direction * step;
      const bool past_limit = direction > 0 ? next >= limit : next <= limit;
      if (past_limit) {
        if (open) {
          if (std::abs(limit - inside) <= tolerance) {
            end = IntervalEnd::kDomain;
            return limit;
          }
          next = 0.5 * (inside + limit);
        } else {
          next = limit;
        }
      }
      if (!stable_at(next)) {
        double outside = next;
        while (std::abs(outside - inside) > tolerance) {
          const double mid = 0.5 * (inside + outside);
          (stable_at(mid) ? inside : outside) = mid;
        }
        end = IntervalEnd::kStabilityLost;
        return inside;
      }
      if (next == limit) {
        end = IntervalEnd::kSearchRange;
        return limit;
      }
      inside = next;
    }
  };
  StableInterval out;
  out.nominal_stable = true;
  out.upper = search(dom.upper, dom.upper_open, +1.0, out.upper_end);
  out.lower = search(dom.lower, dom.lower_open, -1.0, out.lower_end);
  return out;
}

StableInterval stable_interval_bisection(const Params& p, Method method, const ModelErrors& d, double t_lower,
                                         double t_upper, double tolerance, int scan_points) {
  return stable_interval_search(p.errors, d, t_lower, t_upper, tolerance, scan_points, [&](const ModelErrors& e) {
    return controller_max_real(p, method, e) < 0.0;
  });
}

namespace {
StableInterval to_axis_units(StableInterval interval, double base) {
  interval.lower += base;
  interval.upper += base;
  return interval;
}
}  // namespace

StableInterval stable_interval(const Params& p, Method method, ErrorAxis axis, const RobustnessSettings& s) {
  const double base = component(p.errors, axis);
  return to_axis_units(
      stable_interval_closed_form(p, method, unit_direction(axis), s.range_lower - base, s.range_upper - base), base);
}

StableInterval stable_interval_numeric(const Params& p, Method method, ErrorAxis axis, const RobustnessSettings& s) {
  const double base = component(p.errors, axis);
  return to_axis_units(stable_interval_bisection(p, method, unit_direction(axis), s.range_lower - base,
                                                 s.range_upper - base, s.tolerance, s.scan_points),
                       base);
}

}  // namespace impctl::analysis1d
