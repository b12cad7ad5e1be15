#include "impctl/analysis1d/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "impctl/analysis1d/closed_forms.hpp"
#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/sampled_loop.hpp"

namespace impctl::analysis1d {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// grid points refined (the most accurate with a proof): more find the better of several basins
constexpr std::size_t kStarts = 12;

// the continuous loop's response, exactly, by one matrix exponential of the step: X(t + h) =
// e^{Ah} X(t) + (int_0^h e^{As} ds) B V, V held (the same numbers as exact_response, cheaper)
double continuous_rms(const Params& p, Method method, ResponseKind kind, const AccuracySettings& a) {
  const ClosedLoop loop = compose_closed_loop(p, method);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 5, 1> x = Eigen::Matrix<double, 5, 1>::Zero(), ref = x;
  x(4) = ref(4) = 1.0;
  switch (kind) {
    case ResponseKind::kForceStep: v(2) = a.force_step; break;
    case ResponseKind::kX0Step: v(0) = a.x0_step; break;
    case ResponseKind::kOffset:
      x(kXp) = a.offset;
      ref(kXm) = a.offset;
      break;
  }
  const Eigen::Matrix<double, 5, 5> step = held_input_step(loop, v, a.duration / static_cast<double>(a.samples - 1));
  double sum = 0.0;
  for (int k = 0; k < a.samples; ++k) {
    // offset: the reference is the model's free response from x = delta (accuracy.hpp)
    const double reference = kind == ResponseKind::kOffset ? ref(kXm) : x(kXm);
    const double e = x(kXp) - reference;
    sum += e * e;
    x = step * x;
    ref = step * ref;
  }
  return std::sqrt(sum / static_cast<double>(a.samples));
}

ResponseKind response_kind(AccuracyCriterion c) {
  switch (c) {
    case AccuracyCriterion::kX0Step: return ResponseKind::kX0Step;
    case AccuracyCriterion::kOffset: return ResponseKind::kOffset;
    default: return ResponseKind::kForceStep;
  }
}

int free_parameters(Method m) {
  switch (m) {
    case Method::kDynamicsBased: return 0;
    case Method::kPositionBased: return 2;
    case Method::kInstantaneousModel: return 3;
  }
  return 0;
}

struct Candidate {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // log10 P, log10 D, log10 Delta t
  double accuracy = kInf;
};

class Search {
 public:
  Search(const Params& p, Method m, const TuneSettings& s) : p_(p), m_(m), s_(s), dims_(free_parameters(m)) {
    lo_ << std::log10(s.p_gain.lower), std::log10(s.d_gain.lower), std::log10(s.im_step.lower);
    hi_ << std::log10(s.p_gain.upper), std::log10(s.d_gain.upper), std::log10(s.im_step.upper);
    counts_ << s.grid, s.grid, s.grid / 2 + 1;
  }

  Params at(const Eigen::Vector3d& x) const {
    return with_design(p_, m_, InnerLoopGains{std::pow(10.0, x(0)), std::pow(10.0, x(1))}, std::pow(10.0, x(2)));
  }
  double accuracy(const Eigen::Vector3d& x) const {
    const double a = design_accuracy(at(x), m_, s_);
    return std::isfinite(a) ? a : kInf;
  }
  bool robust(const Eigen::Vector3d& x) {
    ++evaluated_;
    return prove_box_stability(at(x), m_, s_.box, s_.requirement).stable;
  }

  Design run(const std::vector<Eigen::Vector3d>& seeds) {
    // the grid, by accuracy
    std::vector<Candidate> grid;
    const int n2 = dims_ > 2 ? counts_(2) : 1;
    for (int i = 0; i < counts_(0); ++i) {
      for (int j = 0; j < counts_(1); ++j) {
        for (int k = 0; k < n2; ++k) {
          Candidate c;
          c.x << coordinate(0, i), coordinate(1, j), dims_ > 2 ? coordinate(2, k) : std::log10(p_.im_step);
          c.accuracy = accuracy(c.x);
          grid.push_back(c);
        }
      }
    }
    const int grid_points = static_cast<int>(grid.size());
    std::stable_sort(grid.begin(), grid.end(), [](const Candidate& a, const Candidate& b) { return a.accuracy < b.accuracy; });
    std::vector<Candidate> starts;
    for (const Eigen::Vector3d& x : seeds) {
      if (robust(x)) starts.push_back({x, accuracy(x)});
    }
    for (const Candidate& c : grid) {
      if (starts.size() >= seeds.size() + kStarts) break;
      if (c.accuracy < kInf && robust(c.x)) starts.push_back(c);
    }
    Design d;
    d.method = m_;
    d.grid_points = grid_points;
    if (starts.empty()) {
      d.evaluated = evaluated_;
      return d;
    }
    Candidate best;
    for (const Candidate& start : starts) {
      const Candidate c = refine(start);
      if (c.accuracy < best.accuracy) best = c;
    }
    const Params chosen = at(best.x);
    d.found = true;
    d.gains = m_ == Method::kPositionBased ? chosen.pb : chosen.im;
    d.im_step = chosen.im_step;
    d.accuracy = best.accuracy;
    d.proof = prove_box_stability(chosen, m_, s_.box, s_.requirement);
    d.box_factor = box_stability_factor(chosen, m_, s_.box, s_.requirement);
    d.evaluated = evaluated_;
    return d;
  }

 private:
  double coordinate(int axis, int i) const {
    const int n = counts_(axis);
    return n == 1 ? 0.5 * (lo_(axis) + hi_(axis)) : lo_(axis) + (hi_(axis) - lo_(axis)) * i / (n - 1);
  }

  // pattern search in log space over every direction of {-1, 0, 1}^dims (the diagonals too: the
  // optimum lies on the robustness boundary, along which a move of one parameter alone fails), a
  // move only to a more accurate design with a proof, the step halved when none is
  Candidate refine(Candidate c) {
    Eigen::Vector3d step;
    for (int a = 0; a < 3; ++a) step(a) = (hi_(a) - lo_(a)) / std::max(1, counts_(a) - 1);
    std::vector<Eigen::Vector3d> directions;
    const int n = dims_ == 3 ? 27 : 9;
    for (int code = 0; code < n; ++code) {
      const Eigen::Vector3d d(code % 3 - 1, (code / 3) % 3 - 1, dims_ == 3 ? code / 9 - 1 : 0);
      if (!d.isZero()) directions.push_back(d);
    }
    // the axes first, then the diagonals
    std::stable_sort(directions.begin(), directions.end(),
                     [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.cwiseAbs().sum() < b.cwiseAbs().sum(); });
    for (int iteration = 0; iteration < 20000; ++iteration) {
      bool moved = false;
      for (const Eigen::Vector3d& d : directions) {
        Eigen::Vector3d x = c.x + d.cwiseProduct(step);
        for (int a = 0; a < 3; ++a) x(a) = std::clamp(x(a), lo_(a), hi_(a));
        if (x == c.x) continue;
        const double acc = accuracy(x);
        if (acc < c.accuracy && robust(x)) {
          c = {x, acc};
          moved = true;
          break;
        }
      }
      if (moved) continue;
      step /= 2.0;
      double largest = 0.0;
      for (int a = 0; a < dims_; ++a) largest = std::max(largest, step(a));
      if (largest < s_.refine_tolerance) break;
    }
    return c;
  }

  const Params& p_;
  Method m_;
  const TuneSettings& s_;
  int dims_;
  Eigen::Vector3d lo_, hi_;
  Eigen::Vector3i counts_;
  long evaluated_ = 0;
};
}  // namespace

std::string_view accuracy_criterion_key(AccuracyCriterion c) {
  switch (c) {
    case AccuracyCriterion::kEigen: return "eigen";
    case AccuracyCriterion::kForceStep: return "force_step";
    case AccuracyCriterion::kX0Step: return "x0_step";
    case AccuracyCriterion::kOffset: return "offset";
  }
  return "?";
}

std::optional<AccuracyCriterion> accuracy_criterion_from_key(std::string_view key) {
  for (auto c : {AccuracyCriterion::kEigen, AccuracyCriterion::kForceStep, AccuracyCriterion::kX0Step,
                 AccuracyCriterion::kOffset}) {
    if (accuracy_criterion_key(c) == key) return c;
  }
  return std::nullopt;
}

ParamErrors validate(const TuneSettings& s) {
  ParamErrors errors = validate(s.box, "--uncertainty ");
  const ParamErrors req = validate(s.requirement);
  errors.insert(errors.end(), req.begin(), req.end());
  const ParamErrors resp = validate(s.response);
  errors.insert(errors.end(), resp.begin(), resp.end());
  ParamChecker check(errors);
  const std::pair<const char*, const ParameterRange*> ranges[] = {
      {"--range P", &s.p_gain}, {"--range D", &s.d_gain}, {"--range dt", &s.im_step}};
  for (const auto& [name, r] : ranges) {
    if (!(r->lower > 0.0 && std::isfinite(r->upper) && r->lower <= r->upper)) {
      check.fail(name, format_number(r->lower) + ":" + format_number(r->upper), "must be A:B with 0 < A <= B, finite");
    }
  }
  if (s.im_step.upper > 1.0) check.fail("--range dt", format_number(s.im_step.upper), "must end at most 1 [s]");
  if (s.grid < 2 || s.grid > 101) check.fail("--grid", std::to_string(s.grid), "must be an integer in [2, 101]");
  if (!(s.refine_tolerance >= 1e-8 && s.refine_tolerance <= 1.0)) {
    check.fail("refine_tolerance", format_number(s.refine_tolerance), "must be in [1e-8, 1] [decades]");
  }
  return errors;
}

Params with_design(const Params& p, Method method, const InnerLoopGains& gains, double im_step) {
  Params out = p;
  if (method == Method::kPositionBased) out.pb = gains;
  if (method == Method::kInstantaneousModel) {
    out.im = gains;
    out.im_step = im_step;
  }
  return out;
}

double design_accuracy(const Params& p, Method method, const TuneSettings& s) {
  const StabilityRequirement& req = s.requirement;
  if (s.accuracy == AccuracyCriterion::kEigen) {
    const EigenPair model = pair_from_poly(model_poly(p.impedance));
    if (req.sampled) return sampled_pair_distance(analyze_sampled(compose_sampled_loop(p, method, p.errors, req.sampling)), model);
    return pair_distance(analyze_eigenvalues(compose_closed_loop(p, method)).controller, model);
  }
  const ResponseKind kind = response_kind(s.accuracy);
  if (req.sampled) return response_error(sampled_time_response(p, method, kind, s.response, req.sampling)).rms;
  return continuous_rms(p, method, kind, s.response);
}

Design tune(const Params& p, Method method, const TuneSettings& s) {
  if (method == Method::kDynamicsBased) {
    Design d;
    d.method = method;
    d.accuracy = design_accuracy(p, method, s);
    d.proof = prove_box_stability(p, method, s.box, s.requirement);
    d.found = d.proof.stable;
    d.box_factor = box_stability_factor(p, method, s.box, s.requirement);
    d.evaluated = 1;
    return d;
  }
  return Search(p, method, s).run({});
}

std::vector<ParetoPoint> pareto_front(const Params& p, const TuneSettings& s, const std::vector<double>& factors) {
  std::vector<ParetoPoint> out(factors.size());
  std::array<std::vector<Eigen::Vector3d>, 3> seeds;
  for (std::size_t i = factors.size(); i-- > 0;) {
    ParetoPoint& point = out[i];
    point.factor = factors[i];
    point.box = scaled_box(s.box, factors[i]);
    TuneSettings at = s;
    at.box = point.box;
    for (std::size_t m = 0; m < kAllMethods.size(); ++m) {
      const Method method = kAllMethods[m];
      Design d = method == Method::kDynamicsBased ? tune(p, method, at) : Search(p, method, at).run(seeds[m]);
      if (d.found && method != Method::kDynamicsBased) {
        seeds[m] = {Eigen::Vector3d(std::log10(d.gains.p_gain), std::log10(d.gains.d_gain),
                                    std::log10(method == Method::kInstantaneousModel ? d.im_step : p.im_step))};
      }
      point.designs[m] = d;
    }
  }
  return out;
}

}  // namespace impctl::analysis1d
