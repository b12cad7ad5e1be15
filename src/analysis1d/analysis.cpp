#include "impctl/analysis1d/analysis.hpp"

#include <cmath>

#include "impctl/sampling.hpp"

#include <cmath>

namespace impctl::analysis1d {

ParamErrors validate(const AnalysisConfig& c) {
  ParamErrors errors = validate(c.params);
  const ParamErrors r = validate(c.robustness);
  errors.insert(errors.end(), r.begin(), r.end());
  const ParamErrors a = validate(c.accuracy);
  errors.insert(errors.end(), a.begin(), a.end());
  if (r.empty()) {
    ParamChecker check(errors);
    const double lo = c.robustness.range_lower;
    const double hi = c.robustness.range_upper;
    const struct {
      const char* field;
      double value;
    } configured[] = {{"errors.eps_M", c.params.errors.eps_m},
                      {"errors.eps_B", c.params.errors.eps_b},
                      {"errors.eps_K", c.params.errors.eps_k}};
    for (const auto& e : configured) {
      if (std::isfinite(e.value) && (e.value < lo || e.value > hi)) {
        check.fail(e.field, format_number(e.value),
                   "must lie in robustness.range [" + format_number(lo) + ", " + format_number(hi) + "]");
      }
    }
  }
  return errors;
}

ParamErrors discrete_time_warnings(const AnalysisConfig& c) {
  ParamErrors w;
  const MassSpringDamper& m = c.params.impedance;
  warn_omega_step(w, "im.integration_step", c.params.im_step, std::sqrt(m.stiffness / m.mass), c.params.im_step,
                  "the desired impedance", "im.integration_step");
  return w;
}

AnalysisReport analyze(const AnalysisConfig& c) {
  AnalysisReport report;
  std::size_t i = 0;
  for (Method m : kAllMethods) {
    MethodReport& r = report.methods[i++];
    r.method = m;
    r.loop = compose_closed_loop(c.params, m);
    r.eigen = analyze_eigenvalues(r.loop);
    r.table1 = table1_poly(c.params, m);
    r.robustness = {stable_interval(c.params, m, ErrorAxis::kMass, c.robustness),
                    stable_interval(c.params, m, ErrorAxis::kDamping, c.robustness),
                    stable_interval(c.params, m, ErrorAxis::kStiffness, c.robustness)};
    r.robustness_check = {stable_interval_numeric(c.params, m, ErrorAxis::kMass, c.robustness),
                          stable_interval_numeric(c.params, m, ErrorAxis::kDamping, c.robustness),
                          stable_interval_numeric(c.params, m, ErrorAxis::kStiffness, c.robustness)};
    if (c.robustness.has_direction) {
      r.along_direction = stable_interval_closed_form(c.params, m, c.robustness.direction, c.robustness.range_lower,
                                                      c.robustness.range_upper);
    }
    r.accuracy = accuracy(c.params, m, c.accuracy);
    report.model = r.eigen.model;
  }
  return report;
}

}  // namespace impctl::analysis1d
