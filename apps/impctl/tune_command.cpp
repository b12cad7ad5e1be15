// impctl tune: the most accurate design of each method that is proven stable over a box of model
// errors (tuner.hpp, robust_box.hpp; docs/tuning.md).

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

#include "commands.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/robot_files/robot_query.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "output.hpp"
#include "output_file.hpp"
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

int run_tune(const TuneOptions& o) {
  ParamErrors errors;
  refuse_outputs_over_inputs({{"--csv", o.csv_path}, {"--validation-csv", o.validation_csv}},
                             {{"--config", o.config_path}, {"--robot", o.robot}, {"--scenario", o.scenario}, {"--along", o.along}},
                             errors);
  if (!errors.empty()) return report_errors(errors);
  if (!o.scenario.empty()) return run_tune_scenario(o);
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
  std::vector<Method> methods = search_options(o, s, errors);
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
    // the Pareto front's largest box keeps the estimated mass positive
    const double centre = 0.5 * (s.box.eps_m.lower + s.box.eps_m.upper), half = 0.5 * (s.box.eps_m.upper - s.box.eps_m.lower);
    if (o.pareto > 0 && bad.empty() && !(centre - o.pareto_max * half > -1.0)) {
      errors.push_back({"--pareto-max", format_number(o.pareto_max),
                        "scales eps_M's range below -1 (the estimated mass must stay positive); at most " +
                            format_number((centre + 1.0) / half * 0.999)});
    }
  }
  // a real arm: per axis, its apparent mass over the region is the plant's mass, and the range
  // of that mass there joins eps_M's uncertainty (a controller that believes the nominal mass)
  struct Case {
    std::string label;  // "" without --robot
    std::string axis;
    Params params;
    TuneSettings settings;
    double mass_min = 0.0, mass_max = 0.0;
    int configurations = 0;
  };
  std::vector<Case> cases;
  std::string along_arm_name;
  const bool along = !o.along.empty();
  if (o.robot.empty() && !along) {
    cases.push_back({"", "", p, s});
  } else if (errors.empty()) {
    const std::string view = along ? "--along" : "--robot";
    for (const auto& ov : overrides) {
      if (ov.key == "plant.mass" || ov.key == "plant.gain") {
        errors.push_back({"--set " + ov.key, ov.value, "conflicts with " + view + ", which gives the plant's mass"});
      }
    }
    if (along && !o.robot.empty()) errors.push_back({"--robot", o.robot, "conflicts with --along, whose arm is the scenario's"});
    if (along && !o.at.empty()) errors.push_back({"--at", o.at, "is --robot's region; --along follows the scenario's run"});
    if (!(std::isfinite(o.spread) && o.spread >= 0.0 && o.spread <= 10.0)) {
      errors.push_back({"--spread", format_number(o.spread), "must be in [0, 10] [rad or m]"});
    }
    if (o.samples < 1 || o.samples > 100000) {
      errors.push_back({"--samples", std::to_string(o.samples), "must be an integer in [1, 100000]"});
    }
    robot_files::RobotQuery query;
    query.source.model = o.robot;
    query.source.tip = o.tip;
    query.source.site = o.site;
    if (!o.at.empty()) query.at = parse_list(o.at, "--at", errors);
    query.task = "x";
    std::vector<std::pair<std::string, TaskAxes>> axes;
    std::istringstream list(o.axis);
    for (std::string name; std::getline(list, name, ',');) {
      const auto parsed = TaskAxes::parse(name);
      if (!parsed || parsed->size() != 1) {
        errors.push_back({"--axis", "'" + name + "'", "each must be one of x, y, z, rx, ry, rz"});
      } else {
        axes.emplace_back(name, *parsed);
      }
    }
    robot_files::RobotQueryResult arm;
    TuningScenario along_run;
    if (errors.empty() && !along) {
      arm = robot_files::resolve_robot_query(query, "--");
      errors.insert(errors.end(), arm.errors.begin(), arm.errors.end());
    }
    if (errors.empty() && along) {
      std::cerr << "impctl: tune: the scenario's nominal DB-IC run, for the arm's configurations along the task\n";
      load_tuning_scenario(o.along, {}, along_run, errors);
    }
    if (!errors.empty()) return report_errors(errors);
    const RobotModel& model = along ? *along_run.plant : *arm.model;
    // the configurations: --robot's region (the centre, then seeded draws within +-spread, in
    // range), or --along's run (its samples, evenly thinned to --samples)
    std::vector<JointVector> configurations;
    if (along) {
      const std::size_t n = along_run.q.size(), want = static_cast<std::size_t>(o.samples);
      if (want >= n) {
        configurations = along_run.q;
      } else {
        // the first and the last sample, and want - 2 evenly between
        for (std::size_t k = 0; k < want; ++k) configurations.push_back(along_run.q[want == 1 ? 0 : k * (n - 1) / (want - 1)]);
      }
    } else {
      std::mt19937_64 rng(20031590685ULL);
      std::uniform_real_distribution<double> u(-o.spread, o.spread);
      for (int k = 0; k < o.samples; ++k) {
        JointVector q = arm.q;
        if (k > 0) {
          for (int i = 0; i < q.size(); ++i) {
            const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
            q(i) = std::clamp(q(i) + u(rng), j.position_min, j.position_max);
          }
        }
        configurations.push_back(q);
      }
    }
    std::string where;
    if (along) {
      where = "along the nominal DB-IC run of " + o.along;
    } else {
      where = "within +-" + format_number(o.spread) + " of q = [";
      for (int i = 0; i < arm.q.size(); ++i) where += (i ? ", " : "") + format_number(arm.q(i));
      where += "]";
    }
    const std::string arm_name = along ? along_run.arm_name : o.robot;
    along_arm_name = arm_name;
    RobotData d = model.make_data();
    const JointVector zero = JointVector::Zero(model.joint_count());
    for (const auto& [name, axis] : axes) {
      if (axis.size() > model.joint_count()) continue;
      double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
      int used = 0;
      for (const JointVector& q : configurations) {
        model.compute(q, zero, d);
        // a configuration with a singular H, or where the arm cannot move along the axis, has no
        // apparent mass along it (rounding would give 1e31 kg and an eps_M box of 1e15)
        if (!(inertia_pivot_ratio(d) >= kMinInertiaPivotRatio) || !(axis_mobility(d, axis.axis(0)) >= kMinAxisMobility)) continue;
        const double lambda = task_space_inertia(d, axis).lambda(0, 0);  // 1 / (u^T J H^-1 J^T u)
        if (!(std::isfinite(lambda) && lambda > 0.0)) continue;
        lo = std::min(lo, lambda);
        hi = std::max(hi, lambda);
        ++used;
      }
      if (used == 0) {
        errors.push_back({"--axis", name, "the arm cannot move along it anywhere " + where + " (singular)"});
        continue;
      }
      Case c{"", name, p, s, lo, hi, used};
      // the controller believes the geometric mean: its relative error spans m_nom / m - 1 over
      // the region, compounded with the given eps_M range
      const double nominal = std::sqrt(lo * hi);
      c.params.plant.mass = nominal;
      c.settings.box.eps_m = {(1.0 + s.box.eps_m.lower) * nominal / hi - 1.0, (1.0 + s.box.eps_m.upper) * nominal / lo - 1.0};
      std::ostringstream line;
      const char* unit = name[0] == 'r' ? " kg m^2" : " kg";
      line << "axis " << name << ": apparent mass of " << arm_name << " over " << used << " configurations " << where
           << ": " << sci(lo) << " to " << sci(hi) << unit << "; plant.mass = " << sci(nominal) << unit
           << " (their geometric mean), the config's damping and stiffness kept\n";
      c.label = line.str();
      cases.push_back(c);
    }
    if (cases.empty() && errors.empty()) {
      errors.push_back({"--axis", o.axis, "no axis the arm can move along (it has " + std::to_string(model.joint_count()) + " joints)"});
    }
    for (const Case& c : cases) {
      const ParamErrors bad = validate(c.settings);
      errors.insert(errors.end(), bad.begin(), bad.end());
      const ErrorRange& m = c.settings.box.eps_m;
      const double centre = 0.5 * (m.lower + m.upper), half = 0.5 * (m.upper - m.lower);
      if (o.pareto > 0 && !(centre - o.pareto_max * half > -1.0)) {
        errors.push_back({"--pareto-max", format_number(o.pareto_max),
                          "scales axis " + c.axis + "'s eps_M range below -1 (the estimated mass must stay positive); at most " +
                              format_number((centre + 1.0) / half * 0.999)});
      }
    }
  }
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);

  struct Result {
    std::vector<Design> designs;
    std::vector<ParetoPoint> front;
  };
  std::vector<Result> results;
  for (const Case& c : cases) {
    Result r;
    for (Method m : methods) r.designs.push_back(tune(c.params, m, c.settings));
    if (o.pareto > 0) {
      std::vector<double> factors;
      for (int k = 1; k <= o.pareto; ++k) factors.push_back(o.pareto_max * k / o.pareto);
      std::cerr << "impctl: tune: the Pareto front, " << o.pareto << " boxes x 3 methods\n";
      r.front = pareto_front(c.params, c.settings, factors);
    }
    results.push_back(std::move(r));
  }

  const bool robot = !o.robot.empty() || along;
  if (!o.csv_path.empty()) {
    std::ostringstream csv;
    const std::string axis_column = robot ? "axis," : "";
    if (o.pareto > 0) {
      csv << axis_column
          << "factor,eps_M_lower,eps_M_upper,eps_B_lower,eps_B_upper,eps_K_lower,eps_K_upper,method,found,p_gain,d_gain,"
             "integration_step,accuracy,box_factor\n";
    } else {
      csv << axis_column << "method,found,p_gain,d_gain,integration_step,accuracy,box_factor\n";
    }
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string prefix = robot ? cases[i].axis + "," : "";
      if (o.pareto > 0) {
        for (const ParetoPoint& pt : results[i].front) {
          for (const Design& d : pt.designs) {
            csv << prefix << format_number(pt.factor) << "," << format_number(pt.box.eps_m.lower) << ","
                << format_number(pt.box.eps_m.upper) << "," << format_number(pt.box.eps_b.lower) << ","
                << format_number(pt.box.eps_b.upper) << "," << format_number(pt.box.eps_k.lower) << ","
                << format_number(pt.box.eps_k.upper) << "," << design_csv_row(d) << "\n";
          }
        }
      } else {
        for (const Design& d : results[i].designs) csv << prefix << design_csv_row(d) << "\n";
      }
    }
    if (const std::string why = write_whole_file(o.csv_path, csv.str()); !why.empty()) {
      return report_write_failure("--csv", o.csv_path, why);
    }
  }

  if (o.json) {
    if (!robot) {
      std::cout << tune_json(p, s, results[0].designs, results[0].front).dump(2) << "\n";
      return kExitOk;
    }
    nlohmann::json j;
    j["schema"] = "impctl.tune/1";
    j["version"] = version_json();
    j["robot"] = along ? along_arm_name : o.robot;
    if (along) j["along"] = o.along;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& c = cases[i];
      j["axes"].push_back({{"axis", c.axis},
                           {"mass_min", c.mass_min},
                           {"mass_max", c.mass_max},
                           {"mass_nominal", c.params.plant.mass},
                           {"configurations", c.configurations},
                           {"tune", tune_json(c.params, c.settings, results[i].designs, results[i].front)}});
    }
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }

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
    const TuneSettings& cs = cases[i].settings;
    os << "\n" << cases[i].label;
    os << "box: eps_M " << range_text(cs.box.eps_m) << "  eps_B " << range_text(cs.box.eps_b) << "  eps_K "
       << range_text(cs.box.eps_k) << "\n\n";
    os << design_table(results[i].designs);
    os << "  box factor: the largest scaling of the box about its centre that keeps a proof; just past it stability is lost\n";
    if (!results[i].front.empty()) {
      os << "\nPareto front: the best accuracy " << unit << " each method reaches as the box grows about its centre\n";
      os << pad("factor", 8) << pad("DB-IC", 12) << pad("PB-IC", 12) << "IM-IC\n";
      for (const ParetoPoint& pt : results[i].front) {
        os << pad(fixed(pt.factor, 3), 8);
        for (std::size_t m = 0; m < pt.designs.size(); ++m) {
          const Design& d = pt.designs[m];
          os << pad(d.found ? sci(d.accuracy) : "none", m + 1 < pt.designs.size() ? 12 : 0);
        }
        os << "\n";
      }
    }
  }
  std::cout << os.str();
  return kExitOk;
}

}  // namespace impctl::app
