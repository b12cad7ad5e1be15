#include "impctl/json/tune_json.hpp"

#include <cmath>

#include "impctl/json/analysis_json.hpp"

namespace impctl::io {

namespace {
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

nlohmann::json to_json(const std::array<analysis1d::SampledMethodReport, 3>& sampled, const analysis1d::SampledSettings& s) {
  nlohmann::json j;
  j["period"] = s.period;
  j["delay"] = s.delay;
  j["pb_scheme"] = std::string(scheme_key(s.pb_scheme));
  for (const auto& r : sampled) {
    nlohmann::json m;
    for (Eigen::Index i = 0; i < r.eigen.controller.size(); ++i) {
      m["controller_z"].push_back(complex_json(r.eigen.controller(i)));
      m["controller_s"].push_back(complex_json(r.eigen.controller_s(i)));
    }
    m["model_z"] = {complex_json(r.eigen.model[0]), complex_json(r.eigen.model[1])};
    m["controller_radius"] = r.eigen.controller_radius;
    m["stable"] = r.eigen.stable;
    const char* keys[3] = {"eps_M", "eps_B", "eps_K"};
    for (std::size_t i = 0; i < 3; ++i) {
      m["robustness"][keys[i]] = to_json(r.robustness[i]);
      m["robustness_check"][keys[i]] = to_json(r.robustness_check[i]);
    }
    j["methods"][std::string(method_name(r.method))] = m;
  }
  return j;
}

nlohmann::json to_json(const analysis1d::UncertaintyBox& b) {
  return {{"eps_M", {b.eps_m.lower, b.eps_m.upper}}, {"eps_B", {b.eps_b.lower, b.eps_b.upper}},
          {"eps_K", {b.eps_k.lower, b.eps_k.upper}}};
}

nlohmann::json to_json(const analysis1d::Design& d) {
  nlohmann::json j;
  j["method"] = std::string(method_name(d.method));
  j["found"] = d.found;
  if (d.method != Method::kDynamicsBased && d.found) {
    j["p_gain"] = d.gains.p_gain;
    j["d_gain"] = d.gains.d_gain;
    if (d.method == Method::kInstantaneousModel) j["integration_step"] = d.im_step;
  }
  j["accuracy"] = finite_or_null(d.accuracy);
  j["box_factor"] = d.box_factor;
  j["proof"] = {{"stable", d.proof.stable},
                {"argument", d.proof.argument},
                {"vertices", d.proof.vertices_checked},
                {"edges", d.proof.edges_checked},
                {"worst", finite_or_null(d.proof.worst)},
                {"reason", d.proof.reason}};
  if (d.proof.has_witness) {
    j["proof"]["witness"] = {{"eps_M", d.proof.witness.eps_m}, {"eps_B", d.proof.witness.eps_b}, {"eps_K", d.proof.witness.eps_k}};
  }
  j["designs_evaluated"] = d.evaluated;
  j["grid_points"] = d.grid_points;
  return j;
}

nlohmann::json tune_json(const analysis1d::Params& p, const analysis1d::TuneSettings& s,
                         const std::vector<analysis1d::Design>& designs,
                         const std::vector<analysis1d::ParetoPoint>& front) {
  nlohmann::json j;
  j["schema"] = "impctl.tune/1";
  j["version"] = version_json();
  j["box"] = to_json(s.box);
  j["accuracy_criterion"] = std::string(accuracy_criterion_key(s.accuracy));
  j["errors"] = {{"eps_M", p.errors.eps_m}, {"eps_B", p.errors.eps_b}, {"eps_K", p.errors.eps_k}};
  j["requirement"] = {{"sampled", s.requirement.sampled},
                      {"min_damping", s.requirement.min_damping},
                      {"max_radius", s.requirement.max_radius}};
  if (s.requirement.sampled) {
    j["requirement"]["period"] = s.requirement.sampling.period;
    j["requirement"]["delay"] = s.requirement.sampling.delay;
  }
  j["designs"] = nlohmann::json::array();
  for (const auto& d : designs) j["designs"].push_back(to_json(d));
  j["pareto"] = nlohmann::json::array();
  for (const auto& pt : front) {
    nlohmann::json row{{"factor", pt.factor}, {"box", to_json(pt.box)}};
    for (const auto& d : pt.designs) row["designs"].push_back(to_json(d));
    j["pareto"].push_back(row);
  }
  return j;
}

nlohmann::json tune_arm_json(const std::string& arm, const std::string& along,
                             const std::vector<analysis1d::ArmAxisTuning>& axes) {
  nlohmann::json j;
  j["schema"] = "impctl.tune/1";
  j["version"] = version_json();
  j["robot"] = arm;
  if (!along.empty()) j["along"] = along;
  j["axes"] = nlohmann::json::array();
  for (const analysis1d::ArmAxisTuning& a : axes) {
    j["axes"].push_back({{"axis", task_axis_name(a.axis)},
                         {"mass_min", a.mass.min},
                         {"mass_max", a.mass.max},
                         {"mass_nominal", a.params.plant.mass},
                         {"configurations", a.mass.count},
                         {"tune", tune_json(a.params, a.settings, a.designs, a.front)}});
  }
  return j;
}

namespace {
nlohmann::json validation_json(const analysis1d::ContactValidation& v) {
  nlohmann::json j;
  j["command"] = v.sweep_command;
  j["complete"] = v.complete;
  j["contact_tolerance"] = v.contact_tolerance;
  for (std::size_t m = 0; m < v.nominal_tuned.size() && m < v.nominal_configured.size(); ++m) {
    j["nominal"].push_back({{"method", std::string(method_name(kAllMethods[m]))},
                            {"rms_impedance_error_configured", finite_or_null(v.nominal_configured[m])},
                            {"rms_impedance_error_tuned", finite_or_null(v.nominal_tuned[m])}});
  }
  for (const analysis1d::ValidationVerdict& m : v.methods) {
    j["methods"].push_back({{"method", std::string(method_name(m.method))},
                            {"runs", m.runs},
                            {"stable", m.stable},
                            {"passed", m.passed},
                            {"worst_time_out_of_model_contact_fraction", m.worst_miss},
                            {"most_contact_losses", m.most_losses},
                            {"model_contact_losses", m.model_losses},
                            {"worst_rms_impedance_error", m.worst_rms},
                            {"worst_peak_force", m.worst_peak_force},
                            {"first_failure", m.first_failure}});
  }
  return j;
}
}  // namespace

nlohmann::json tune_scenario_json(const analysis1d::ContactTuning& t) {
  const analysis1d::NormalProblem& n = t.problem;
  const analysis1d::Params& p = t.params;
  nlohmann::json j;
  j["schema"] = "impctl.tune/1";
  j["version"] = version_json();
  j["scenario"] = {{"file", n.scenario},
                   {"arm", n.arm},
                   {"normal", {n.normal(0), n.normal(1), n.normal(2)}},
                   {"mass_min", n.mass.min},
                   {"mass_max", n.mass.max},
                   {"mass_nominal", n.mass.geometric_mean()},
                   {"configurations", n.mass.count}};
  j["problem"] = {{"plant", {{"mass", p.plant.mass}, {"damping", p.plant.damping}, {"stiffness", p.plant.stiffness}}},
                  {"impedance", {{"mass", p.impedance.mass}, {"damping", p.impedance.damping}, {"stiffness", p.impedance.stiffness}}},
                  {"im_predictor", std::string(scheme_key(p.im_predictor))},
                  {"pb_scheme", std::string(scheme_key(n.pb_scheme))}};
  j["tune"] = tune_json(p, t.settings, t.designs, {});
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& [key, value] : t.keys) keys[key] = std::stod(value);
  j["scenario_keys"] = keys;
  if (t.validation) j["validation"] = validation_json(*t.validation);
  return j;
}

}  // namespace impctl::io
