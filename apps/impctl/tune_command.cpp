// impctl tune: the most accurate design of each method that is proven stable over a box of model
// errors (tuner.hpp, robust_box.hpp; docs/tuning.md).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "impctl/analysis1d/arm_tuning.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_tuning.hpp"
#include "output.hpp"
#include "output_file.hpp"
#include "scenario_inputs.hpp"
#include "tune_scenario.hpp"
#include "tune_text.hpp"

namespace impctl::app {

using namespace impctl::analysis1d;
using namespace impctl::app::tune_text;

namespace tune_text {

// "NAME=A:B" -> NAME, A, B; errors name `flag`
bool parse_range(const std::string& text, const std::string& flag, std::string& name, double& lo, double& hi,
                 ParamErrors& errors) {
  const auto eq = text.find('='), colon = text.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos) {
    errors.push_back({flag, "'" + text + "'", "must be NAME=A:B"});
    return false;
  }
  name = text.substr(0, eq);
  const std::vector<double> lo_v = parse_list(text.substr(eq + 1, colon - eq - 1), flag + " " + name, errors);
  const std::vector<double> hi_v = parse_list(text.substr(colon + 1), flag + " " + name, errors);
  if (lo_v.size() != 1 || hi_v.size() != 1) {
    if (lo_v.size() + hi_v.size() != 2) errors.push_back({flag + " " + name, "'" + text + "'", "must be NAME=A:B, two numbers"});
    return false;
  }
  lo = lo_v[0];
  hi = hi_v[0];
  return true;
}

std::string sci(double v) {
  if (!std::isfinite(v)) return format_number(v);
  char b[32];
  std::snprintf(b, sizeof(b), "%.4g", v);
  return b;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", v);
  return b;
}

std::string range_text(const ErrorRange& r) { return "[" + short_number(r.lower) + ", " + short_number(r.upper) + "]"; }

std::string proof_text(const Design& d) {
  if (d.method != Method::kDynamicsBased && !d.found) return "no design in the search space has a proof";
  const BoxProof& p = d.proof;
  if (!p.stable) return p.reason;
  if (p.argument == "vertices") return "Routh: a1, a0 > 0 at all " + std::to_string(p.vertices_checked) + " vertices (affine in eps)";
  if (p.argument == "vertices+edge") {
    return "Routh at the 8 vertices; least zeta " + fixed(p.worst, 4) + " on the worst edge (closed form)";
  }
  return "Edge Theorem: no root crosses the circle on any of the " + std::to_string(p.edges_checked) +
         " edges; max |z| at the vertices " + fixed(p.worst, 6);
}

std::string csv_number(double v) { return std::isfinite(v) ? format_number(v) : ""; }

std::string design_csv_row(const Design& d) {
  const bool has = d.method != Method::kDynamicsBased && d.found;
  return std::string(method_name(d.method)) + "," + (d.found ? "1" : "0") + "," + (has ? format_number(d.gains.p_gain) : "") +
         "," + (has ? format_number(d.gains.d_gain) : "") + "," +
         (has && d.method == Method::kInstantaneousModel ? format_number(d.im_step) : "") + "," + csv_number(d.accuracy) +
         "," + format_number(d.box_factor);
}

std::vector<Method> search_options(const TuneOptions& o, TuneSettings& s, ParamErrors& errors) {
  for (const auto& text : o.ranges) {
    std::string name;
    double lo = 0.0, hi = 0.0;
    if (!parse_range(text, "--range", name, lo, hi, errors)) continue;
    if (name == "P") {
      s.p_gain = {lo, hi};
    } else if (name == "D") {
      s.d_gain = {lo, hi};
    } else if (name == "dt") {
      s.im_step = {lo, hi};
    } else {
      errors.push_back({"--range", "'" + text + "'", "must be P, D or dt (IM-IC's Delta t)"});
    }
  }
  if (auto c = accuracy_criterion_from_key(o.accuracy)) {
    s.accuracy = *c;
  } else {
    errors.push_back({"--accuracy", "'" + o.accuracy + "'", "must be eigen, force_step, x0_step or offset"});
  }
  s.grid = o.grid;
  std::vector<Method> methods;
  if (o.method == "all") {
    methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(o.method)) {
    methods.push_back(*m);
  } else {
    errors.push_back({"--method", "'" + o.method + "'", "must be db, pb, im or all"});
  }
  return methods;
}

bool parse_uncertainty(const std::vector<std::string>& texts, bool scenario, UncertaintyBox& box, ParamErrors& errors) {
  bool eps_m = false;
  for (const auto& text : texts) {
    std::string name;
    double lo = 0.0, hi = 0.0;
    if (!parse_range(text, "--uncertainty", name, lo, hi, errors)) continue;
    if (name == "eps_M") {
      box.eps_m = {lo, hi};
      eps_m = true;
    } else if (scenario && (name == "eps_B" || name == "eps_K")) {
      errors.push_back({"--uncertainty", "'" + text + "'",
                        "has no counterpart on the scenario's arm: its joints have no damping or stiffness (B_p = K_p = "
                        "0), so " + name + " would scale zero; only eps_M (controller_model.inertia_scale - 1)"});
    } else if (name == "eps_B" || name == "eps_K") {
      (name == "eps_B" ? box.eps_b : box.eps_k) = {lo, hi};
    } else if (scenario) {
      errors.push_back({"--uncertainty", "'" + text + "'", "must be eps_M with --scenario"});
    } else {
      std::string hint = "must be eps_M, eps_B or eps_K";
      if (auto guess = yaml::nearest(name, {"eps_M", "eps_B", "eps_K"})) hint += " (did you mean " + *guess + "?)";
      errors.push_back({"--uncertainty", "'" + text + "'", hint});
    }
  }
  return eps_m;
}

void check_pareto_box(const TuneOptions& o, const UncertaintyBox& box, const std::string& whose, ParamErrors& errors) {
  // the Pareto front's largest box keeps the estimated mass positive
  const double limit = pareto_limit(box);
  if (o.pareto > 0 && !(o.pareto_max < limit)) {
    errors.push_back({"--pareto-max", format_number(o.pareto_max),
                      "scales " + whose + " range below -1 (the estimated mass must stay positive); at most " +
                          format_number(limit * 0.999)});
  }
}

std::string design_table(const std::vector<Design>& designs) {
  std::ostringstream os;
  os << pad("method", 8) << pad("robust", 8) << pad("P [1/s^2]", 11) << pad("D [1/s]", 10) << pad("Delta t [s]", 12)
     << pad("accuracy", 11) << pad("box factor", 11) << "proof\n";
  for (const Design& d : designs) {
    const bool has = d.method != Method::kDynamicsBased && d.found;
    os << pad(std::string(method_name(d.method)), 8) << pad(d.found ? "yes" : "NO", 8)
       << pad(has ? sci(d.gains.p_gain) : "-", 11) << pad(has ? sci(d.gains.d_gain) : "-", 10)
       << pad(has && d.method == Method::kInstantaneousModel ? sci(d.im_step) : "-", 12)
       << pad(d.found || d.method == Method::kDynamicsBased ? sci(d.accuracy) : "-", 11) << pad(fixed(d.box_factor, 3), 11)
       << proof_text(d) << "\n";
  }
  return os.str();
}
}  // namespace tune_text

namespace {

// the 1-D config's search: its box (the config's errors, widened by --uncertainty), the search
// options, the stability requirement and the Pareto front's bounds
TuneSettings config_settings(const TuneOptions& o, const yaml::LoadResult& loaded, std::vector<Method>& methods,
                             ParamErrors& errors) {
  const Params& p = loaded.config.params;
  TuneSettings s;
  s.box = {{p.errors.eps_m, p.errors.eps_m}, {p.errors.eps_b, p.errors.eps_b}, {p.errors.eps_k, p.errors.eps_k}};
  parse_uncertainty(o.uncertainty, false, s.box, errors);
  methods = search_options(o, s, errors);
  s.requirement.sampled = o.sampled;
  s.requirement.sampling.period = o.period;
  s.requirement.sampling.delay = o.delay;
  s.requirement.min_damping = o.min_damping;
  s.requirement.max_radius = o.max_radius;
  if (o.sampled && o.min_damping > 0.0) {
    errors.push_back({"--min-damping", format_number(o.min_damping), "is the continuous margin; with --sampled use --max-radius"});
  }
  if (!o.sampled && o.max_radius != 1.0) {
    errors.push_back({"--max-radius", format_number(o.max_radius), "is the sampled-data margin: needs --sampled"});
  }
  s.response = loaded.config.accuracy;
  if (o.pareto < 0 || o.pareto > 50) errors.push_back({"--pareto", std::to_string(o.pareto), "must be an integer in [0, 50]"});
  if (!(o.pareto_max > 0.0 && o.pareto_max <= 16.0)) {
    errors.push_back({"--pareto-max", format_number(o.pareto_max), "must be in (0, 16]"});
  }
  if (loaded.errors.empty()) {
    const ParamErrors bad = validate(s);
    errors.insert(errors.end(), bad.begin(), bad.end());
    if (bad.empty()) check_pareto_box(o, s.box, "eps_M's", errors);
  }
  return s;
}

// what --robot and --along conflict with here (the library checks the rest)
void check_arm_options(const TuneOptions& o, const std::vector<yaml::Override>& overrides, ParamErrors& errors) {
  const std::string view = o.along.empty() ? "--robot" : "--along";
  for (const auto& ov : overrides) {
    if (ov.key == "plant.mass" || ov.key == "plant.gain") {
      errors.push_back({"--set " + ov.key, ov.value, "conflicts with " + view + ", which gives the plant's mass"});
    }
  }
}

std::vector<TaskAxis> parse_axes(const std::string& text, ParamErrors& errors) {
  std::vector<TaskAxis> axes;
  std::istringstream list(text);
  for (std::string name; std::getline(list, name, ',');) {
    const auto parsed = TaskAxes::parse(name);
    if (!parsed || parsed->size() != 1) {
      errors.push_back({"--axis", "'" + name + "'", "each must be one of x, y, z, rx, ry, rz"});
    } else {
      axes.push_back(parsed->axis(0));
    }
  }
  return axes;
}

// --robot and --along: each axis's problem (arm_tuning.hpp, yaml/scenario_tuning.hpp)
std::vector<ArmAxisTuning> arm_problems(const TuneOptions& o, const std::vector<yaml::Override>& overrides,
                                        const Params& p, const TuneSettings& s, yaml::ArmConfigurations& arm,
                                        ParamErrors& errors) {
  check_arm_options(o, overrides, errors);
  yaml::ArmTuningRequest r{o.robot, o.tip, o.site, std::nullopt, o.along, o.spread, o.samples, parse_axes(o.axis, errors)};
  if (!o.at.empty()) r.at = parse_list(o.at, "--at", errors);
  const bool axis_named = std::any_of(errors.begin(), errors.end(), [](const ParamError& e) { return e.field == "--axis"; });
  for (const ParamError& e : yaml::validate(r)) {
    if (!(axis_named && e.field == "--axis")) errors.push_back(e);  // "no axis" when each was refused
  }
  if (!errors.empty()) return {};
  if (!o.along.empty()) std::cerr << "impctl: tune: the scenario's nominal DB-IC run, for the arm's configurations along the task\n";
  std::vector<ArmAxisTuning> problems = yaml::arm_tuning_problems(r, p, s, arm, errors);
  for (const ArmAxisTuning& a : problems) {
    check_pareto_box(o, a.settings.box, std::string("axis ") + task_axis_name(a.axis) + "'s eps_M", errors);
  }
  return problems;
}

std::string pareto_csv_cells(const ParetoPoint& pt) {
  return format_number(pt.factor) + "," + format_number(pt.box.eps_m.lower) + "," + format_number(pt.box.eps_m.upper) + "," +
         format_number(pt.box.eps_b.lower) + "," + format_number(pt.box.eps_b.upper) + "," +
         format_number(pt.box.eps_k.lower) + "," + format_number(pt.box.eps_k.upper) + ",";
}

// the designs, or the Pareto front, as CSV; an axis column for a real arm
std::string designs_csv(const std::vector<ArmAxisTuning>& cases, bool arm, bool pareto) {
  std::ostringstream csv;
  csv << (arm ? "axis," : "");
  if (pareto) csv << "factor,eps_M_lower,eps_M_upper,eps_B_lower,eps_B_upper,eps_K_lower,eps_K_upper,";
  csv << "method,found,p_gain,d_gain,integration_step,accuracy,box_factor\n";
  for (const ArmAxisTuning& c : cases) {
    const std::string prefix = arm ? std::string(task_axis_name(c.axis)) + "," : "";
    if (pareto) {
      for (const ParetoPoint& pt : c.front) {
        for (const Design& d : pt.designs) csv << prefix << pareto_csv_cells(pt) << design_csv_row(d) << "\n";
      }
    } else {
      for (const Design& d : c.designs) csv << prefix << design_csv_row(d) << "\n";
    }
  }
  return csv.str();
}

std::string arm_axis_label(const ArmAxisTuning& a, const std::string& arm_name, const std::string& where) {
  std::ostringstream line;
  const std::string name = task_axis_name(a.axis);
  const char* unit = name[0] == 'r' ? " kg m^2" : " kg";
  line << "axis " << name << ": apparent mass of " << arm_name << " over " << a.mass.count << " configurations " << where
       << ": " << sci(a.mass.min) << " to " << sci(a.mass.max) << unit << "; plant.mass = " << sci(a.params.plant.mass)
       << unit << " (the geometric mean of the least and the largest), the config's damping and stiffness kept\n";
  return line.str();
}

std::string pareto_table(const std::vector<ParetoPoint>& front, const std::string& unit) {
  std::ostringstream os;
  os << "\nPareto front: the best accuracy " << unit << " each method reaches as the box grows about its centre\n";
  os << pad("factor", 8) << pad("DB-IC", 12) << pad("PB-IC", 12) << "IM-IC\n";
  for (const ParetoPoint& pt : front) {
    os << pad(fixed(pt.factor, 3), 8);
    for (std::size_t m = 0; m < pt.designs.size(); ++m) {
      const Design& d = pt.designs[m];
      os << pad(d.found ? sci(d.accuracy) : "none", m + 1 < pt.designs.size() ? 12 : 0);
    }
    os << "\n";
  }
  return os.str();
}

// the text: the settings, then per case (the config, or each axis of the arm) its box, designs
// and Pareto front
std::string tune_text_report(const std::string& origin, const Params& p, const TuneSettings& s,
                             const std::vector<ArmAxisTuning>& cases, const std::vector<std::string>& labels) {
  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): robust tuning of the 1-D loops (docs/tuning.md)\n";
  os << "config: " << origin << "\n";
  os << "stability: ";
  if (s.requirement.sampled) {
    os << "sampled data, T = " << format_number(s.requirement.sampling.period) << " s, delay "
       << s.requirement.sampling.delay << ", every |z| < " << format_number(s.requirement.max_radius);
  } else {
    os << "continuous, Hurwitz" << (s.requirement.min_damping > 0.0 ? ", zeta >= " + format_number(s.requirement.min_damping) : "");
  }
  os << " on the whole box\n";
  const std::string unit = s.accuracy == AccuracyCriterion::kEigen ? "[1/s]" : "[m]";
  os << "accuracy: " << accuracy_criterion_key(s.accuracy) << " " << unit << " at eps = [" << format_number(p.errors.eps_m)
     << ", " << format_number(p.errors.eps_b) << ", " << format_number(p.errors.eps_k) << "] (smaller is better)\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const UncertaintyBox& b = cases[i].settings.box;
    os << "\n" << labels[i];
    os << "box: eps_M " << range_text(b.eps_m) << "  eps_B " << range_text(b.eps_b) << "  eps_K " << range_text(b.eps_k) << "\n\n";
    os << design_table(cases[i].designs);
    os << "  box factor: the largest scaling of the box about its centre that keeps a proof; just past it stability is lost\n";
    if (!cases[i].front.empty()) os << pareto_table(cases[i].front, unit);
  }
  return os.str();
}

}  // namespace

int run_tune(const TuneOptions& o) {
  ParamErrors errors;
  NamedPaths inputs = {{"--config", o.config_path}, {"--robot", o.robot}};
  for (const auto& [key, path] : {std::pair<std::string, std::string>{"--scenario", o.scenario}, {"--along", o.along}}) {
    const NamedPaths file = scenario_inputs(key, path);
    inputs.insert(inputs.end(), file.begin(), file.end());
  }
  refuse_outputs_over_inputs({{"--csv", o.csv_path}, {"--validation-csv", o.validation_csv}}, inputs, errors);
  if (!errors.empty()) return report_errors(errors);
  if (!o.scenario.empty()) return run_tune_scenario(o);
  std::vector<yaml::Override> overrides;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) overrides.push_back(*parsed);
  }
  const auto source = o.config_path.empty() ? yaml::AnalysisConfigSource::builtin()
                                            : yaml::AnalysisConfigSource::from_file(o.config_path);
  const yaml::LoadResult loaded = source.load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  const Params& p = loaded.config.params;
  std::vector<Method> methods;
  const TuneSettings s = config_settings(o, loaded, methods, errors);
  // the cases: the config's problem, or each axis of a real arm (arm_tuning.hpp)
  const bool arm = !o.robot.empty() || !o.along.empty();
  yaml::ArmConfigurations configurations;
  std::vector<ArmAxisTuning> cases;
  if (!arm) {
    cases.push_back({TaskAxis::kX, {}, p, s, {}, {}});
  } else if (errors.empty()) {
    cases = arm_problems(o, overrides, p, s, configurations, errors);
  }
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);
  const std::vector<double> factors = pareto_factors(o.pareto, o.pareto_max);
  for (ArmAxisTuning& c : cases) {
    if (o.pareto > 0) std::cerr << "impctl: tune: the Pareto front, " << o.pareto << " boxes x 3 methods\n";
    TuneResult r = tune_methods(c.params, c.settings, methods, factors);
    c.designs = std::move(r.designs);
    c.front = std::move(r.front);
  }
  if (!o.csv_path.empty()) {
    if (const std::string why = write_whole_file(o.csv_path, designs_csv(cases, arm, o.pareto > 0)); !why.empty()) {
      return report_write_failure("--csv", o.csv_path, why);
    }
  }
  if (o.json) {
    const nlohmann::json j = arm ? tune_arm_json(configurations.name, o.along, cases)
                                 : tune_json(p, s, cases[0].designs, cases[0].front);
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::vector<std::string> labels;
  for (const ArmAxisTuning& c : cases) labels.push_back(arm ? arm_axis_label(c, configurations.name, configurations.where) : "");
  std::cout << tune_text_report(o.config_path.empty() ? "built-in paper example (Sec. 3.5)" : o.config_path, p, s, cases, labels);
  return kExitOk;
}

}  // namespace impctl::app
