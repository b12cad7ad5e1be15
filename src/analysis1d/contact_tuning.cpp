#include "impctl/analysis1d/contact_tuning.hpp"

namespace impctl::analysis1d {

Params normal_params(const NormalProblem& problem) {
  Params p = paper_example();
  p.plant = {problem.mass.geometric_mean(), 0.0, 0.0};
  p.impedance = {problem.impedance_mass, problem.impedance_damping, problem.impedance_stiffness};
  p.im_predictor = problem.im_scheme;
  p.errors = {};
  return p;
}

TuneSettings normal_settings(const NormalProblem& problem, const ErrorRange& eps_m, const TuneSettings& search,
                             double max_radius) {
  TuneSettings s = search;
  s.box = {};
  s.box.eps_m = eps_m;
  s.requirement = {};
  s.requirement.sampled = true;
  s.requirement.sampling.period = problem.period;
  s.requirement.sampling.delay = problem.delay;
  s.requirement.sampling.pb_scheme = problem.pb_scheme;
  s.requirement.max_radius = max_radius;
  return s;
}

std::vector<std::pair<std::string, std::string>> design_keys(const std::vector<Design>& designs) {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const Design& d : designs) {
    if (!d.found || d.method == Method::kDynamicsBased) continue;
    const std::string section = d.method == Method::kPositionBased ? "pb." : "im.";
    keys.emplace_back(section + "p_gain", format_number(d.gains.p_gain));
    keys.emplace_back(section + "d_gain", format_number(d.gains.d_gain));
    if (d.method == Method::kInstantaneousModel) keys.emplace_back("im.integration_step", format_number(d.im_step));
  }
  return keys;
}

}  // namespace impctl::analysis1d
