// impctl tune: the most accurate design of each method that is proven stable over a box of model
// errors (tuner.hpp, robust_box.hpp; docs/tuning.md).

#include <cmath>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "output.hpp"
#include "output_file.hpp"

namespace impctl::app {

namespace {
using namespace impctl::analysis1d;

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

std::string range_text(const ErrorRange& r) { return "[" + format_number(r.lower) + ", " + format_number(r.upper) + "]"; }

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
}  // namespace

int run_tune(const TuneOptions& o) {
  ParamErrors errors;
  std::vector<yaml::Override> overrides;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) overrides.push_back(*parsed);
  }
  const auto source = o.config_path.empty() ? yaml::AnalysisConfigSource::builtin()
                                            : yaml::AnalysisConfigSource::from_file(o.config_path);
  const std::string origin = o.config_path.empty() ? "built-in paper example (Sec. 3.5)" : o.config_path;
  const yaml::LoadResult loaded = source.load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  const Params& p = loaded.config.params;

  TuneSettings s;
  s.box = {{p.errors.eps_m, p.errors.eps_m}, {p.errors.eps_b, p.errors.eps_b}, {p.errors.eps_k, p.errors.eps_k}};
  for (const auto& text : o.uncertainty) {
    std::string name;
    double lo = 0.0, hi = 0.0;
    if (!parse_range(text, "--uncertainty", name, lo, hi, errors)) continue;
    if (name == "eps_M") {
      s.box.eps_m = {lo, hi};
    } else if (name == "eps_B") {
      s.box.eps_b = {lo, hi};
    } else if (name == "eps_K") {
      s.box.eps_k = {lo, hi};
    } else {
      std::string hint = "must be eps_M, eps_B or eps_K";
      if (auto guess = yaml::nearest(name, {"eps_M", "eps_B", "eps_K"})) hint += " (did you mean " + *guess + "?)";
      errors.push_back({"--uncertainty", "'" + text + "'", hint});
    }
  }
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
  if (auto c = accuracy_criterion_from_key(o.accuracy)) {
    s.accuracy = *c;
  } else {
    errors.push_back({"--accuracy", "'" + o.accuracy + "'", "must be eigen, force_step, x0_step or offset"});
  }
  s.grid = o.grid;
  s.response = loaded.config.accuracy;
  std::vector<Method> methods;
  if (o.method == "all") {
    methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(o.method)) {
    methods.push_back(*m);
  } else {
    errors.push_back({"--method", "'" + o.method + "'", "must be db, pb, im or all"});
  }
  if (o.pareto < 0 || o.pareto > 50) errors.push_back({"--pareto", std::to_string(o.pareto), "must be an integer in [0, 50]"});
  if (!(o.pareto_max > 0.0 && o.pareto_max <= 16.0)) {
    errors.push_back({"--pareto-max", format_number(o.pareto_max), "must be in (0, 16]"});
  }
  if (loaded.errors.empty()) {
    const ParamErrors bad = validate(s);
    errors.insert(errors.end(), bad.begin(), bad.end());
    // the Pareto front's largest box keeps the estimated mass positive
    const double centre = 0.5 * (s.box.eps_m.lower + s.box.eps_m.upper), half = 0.5 * (s.box.eps_m.upper - s.box.eps_m.lower);
    if (o.pareto > 0 && bad.empty() && !(centre - o.pareto_max * half > -1.0)) {
      errors.push_back({"--pareto-max", format_number(o.pareto_max),
                        "scales eps_M's range below -1 (the estimated mass must stay positive); at most " +
                            format_number((centre + 1.0) / half * 0.999)});
    }
  }
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);

  std::vector<Design> designs;
  for (Method m : methods) designs.push_back(tune(p, m, s));
  std::vector<ParetoPoint> front;
  if (o.pareto > 0) {
    std::vector<double> factors;
    for (int k = 1; k <= o.pareto; ++k) factors.push_back(o.pareto_max * k / o.pareto);
    std::cerr << "impctl: tune: the Pareto front, " << o.pareto << " boxes x 3 methods\n";
    front = pareto_front(p, s, factors);
  }

  if (!o.csv_path.empty()) {
    std::ostringstream csv;
    if (o.pareto > 0) {
      csv << "factor,eps_M_lower,eps_M_upper,eps_B_lower,eps_B_upper,eps_K_lower,eps_K_upper,method,found,p_gain,d_gain,"
             "integration_step,accuracy,box_factor\n";
      for (const ParetoPoint& pt : front) {
        for (const Design& d : pt.designs) {
          csv << format_number(pt.factor) << "," << format_number(pt.box.eps_m.lower) << "," << format_number(pt.box.eps_m.upper)
              << "," << format_number(pt.box.eps_b.lower) << "," << format_number(pt.box.eps_b.upper) << ","
              << format_number(pt.box.eps_k.lower) << "," << format_number(pt.box.eps_k.upper) << "," << design_csv_row(d) << "\n";
        }
      }
    } else {
      csv << "method,found,p_gain,d_gain,integration_step,accuracy,box_factor\n";
      for (const Design& d : designs) csv << design_csv_row(d) << "\n";
    }
    if (const std::string why = write_whole_file(o.csv_path, csv.str()); !why.empty()) {
      return report_write_failure("--csv", o.csv_path, why);
    }
  }

  if (o.json) {
    std::cout << tune_json(p, s, designs, front).dump(2) << "\n";
    return kExitOk;
  }

  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): robust tuning of the 1-D loops (docs/tuning.md)\n";
  os << "config: " << origin << "\n";
  os << "box: eps_M " << range_text(s.box.eps_m) << "  eps_B " << range_text(s.box.eps_b) << "  eps_K "
     << range_text(s.box.eps_k) << "\n";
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
     << ", " << format_number(p.errors.eps_b) << ", " << format_number(p.errors.eps_k) << "] (smaller is better)\n\n";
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
  os << "  box factor: the largest scaling of the box about its centre that keeps a proof; just past it stability is lost\n";
  if (!front.empty()) {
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
  }
  std::cout << os.str();
  return kExitOk;
}

}  // namespace impctl::app
