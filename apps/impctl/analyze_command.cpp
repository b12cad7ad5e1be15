// impctl analyze: the paper's 1-D accuracy/robustness analysis of one configuration.

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "impctl/analysis1d/sampled_loop.hpp"
#include "impctl/analysis1d/sweep.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/robot_files/robot_query.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "output.hpp"
#include "output_file.hpp"

namespace impctl::app {

namespace {
using namespace impctl::analysis1d;

// "(" / ")": excluded (stability lost, or the domain eps_M > -1); "[" / "]": the search range's end
std::string interval_text(const StableInterval& s, int decimals) {
  if (!s.nominal_stable) return "none (not stable)";
  const std::string lo = (s.lower_end == IntervalEnd::kSearchRange ? "[" : "(") + fixed(s.lower, decimals);
  const std::string hi = fixed(s.upper, decimals) + (s.upper_end == IntervalEnd::kSearchRange ? "]" : ")");
  return lo + ", " + hi;
}

std::string pad(const std::string& s, std::size_t width) {
  // the ± sign is one column but two bytes
  std::size_t columns = 0;
  for (unsigned char c : s) columns += (c & 0xC0) != 0x80;
  return columns >= width ? s + " " : s + std::string(width - columns, ' ');
}

std::string table(const AnalysisReport& report, const AnalysisConfig& c, const std::string& origin) {
  const Params& p = c.params;
  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): 1-D impedance-control analysis (Valency & Zacksenhouse 2003, Sec. 3-4)\n";
  os << "config: " << origin << "   errors: eps_M=" << format_number(p.errors.eps_m)
     << " eps_B=" << format_number(p.errors.eps_b) << " eps_K=" << format_number(p.errors.eps_k)
     << "   IM-IC: Delta t=" << format_number(p.im_step) << " s, predictor " << scheme_key(p.im_predictor) << "\n";
  os << "desired impedance (Eq. 9): lambda_m = " << pair_text(report.model.first, report.model.second, 3)
     << "   omega_m = " << fixed(report.model.omega, 3) << " rad/s   zeta_m = " << fixed(report.model.zeta, 4) << "\n\n";

  os << "Eigenvalues of the controller pair, and the stable interval of each error alone (others as configured)\n";
  os << pad("method", 8) << pad("controller pair [1/s]", 22) << pad("omega_0", 9) << pad("zeta_0", 8) << pad("stable", 8)
     << pad("eps_M", 18) << pad("eps_B", 18) << "eps_K\n";
  for (const auto& m : report.methods) {
    os << pad(std::string(method_name(m.method)), 8) << pad(pair_text(m.eigen.controller.first, m.eigen.controller.second, 3), 22)
       << pad(fixed(m.eigen.controller.omega, 3), 9) << pad(fixed(m.eigen.controller.zeta, 4), 8)
       << pad(m.eigen.stable ? "yes" : "NO", 8) << pad(interval_text(m.robustness[0], 4), 18)
       << pad(interval_text(m.robustness[1], 4), 18) << interval_text(m.robustness[2], 4) << "\n";
  }
  if (c.robustness.has_direction) {
    const ModelErrors& d = c.robustness.direction;
    os << "along eps = configured + t [" << format_number(d.eps_m) << ", " << format_number(d.eps_b) << ", "
       << format_number(d.eps_k) << "], stable for t in:";
    for (const auto& m : report.methods) os << "  " << method_name(m.method) << " " << interval_text(m.along_direction, 4);
    os << "\n";
  }
  os << "  ( or ) : stability is lost there (for eps_M, -1: the estimated mass reaches zero);  [ or ] : end of the search range ["
     << format_number(c.robustness.range_lower) << ", " << format_number(c.robustness.range_upper) << "]\n\n";

  const AccuracySettings& a = c.accuracy;
  os << "Accuracy against the desired impedance (time responses over " << format_number(a.duration) << " s, exact)\n";
  os << pad("method", 8) << pad("|dlambda| [1/s]", 16) << pad("domega/omega", 14) << pad("dzeta/zeta", 12)
     << pad("F step " + format_number(a.force_step) + " N: rms/peak [m]", 30)
     << pad("x0 step " + format_number(a.x0_step) + " m: rms/peak [m]", 31)
     << "offset " << format_number(a.offset) << " m: rms/peak [m]\n";
  const auto sci = [](double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.3e", v);
    return std::string(b);
  };
  for (const auto& m : report.methods) {
    const Accuracy& acc = m.accuracy;
    os << pad(std::string(method_name(m.method)), 8) << pad(fixed(acc.eigen_distance, 3), 16)
       << pad(fixed(acc.omega0_rel_error, 4), 14) << pad(fixed(acc.zeta0_rel_error, 4), 12)
       << pad(sci(acc.force_step.rms) + " / " + sci(acc.force_step.peak), 30)
       << pad(sci(acc.x0_step.rms) + " / " + sci(acc.x0_step.peak), 31) << sci(acc.offset.rms) << " / "
       << sci(acc.offset.peak) << "\n";
  }
  return os.str();
}


std::string complex_text(std::complex<double> z, int decimals) {
  std::string s = fixed(z.real(), decimals);
  if (z.imag() != 0.0) s += (z.imag() < 0.0 ? "-" : "+") + fixed(std::abs(z.imag()), decimals) + "i";
  return s;
}

std::string sampled_table(const AnalysisReport& report, const std::array<SampledMethodReport, 3>& sampled,
                          const SampledSettings& s) {
  std::ostringstream os;
  os << "\nSampled data (sampled_loop.hpp): control period T = " << format_number(s.period) << " s, zero-order hold, "
     << "computation delay " << s.delay << " sample" << (s.delay == 1 ? "" : "s") << "; PB-IC's model stepped "
     << scheme_key(s.pb_scheme) << "\n";
  os << pad("method", 8) << pad("continuous pair [1/s]", 24) << pad("sampled, ln(z)/T [1/s]", 26) << pad("max |z|", 9)
     << pad("stable", 8) << pad("eps_M", 18) << pad("eps_B", 18) << "eps_K\n";
  for (std::size_t i = 0; i < sampled.size(); ++i) {
    const SampledMethodReport& r = sampled[i];
    const EigenAnalysis& c = report.methods[i].eigen;
    // the two s-plane equivalents nearest the continuous pair
    std::string pair = "-";
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index a = 0; a < r.eigen.controller_s.size(); ++a) {
      for (Eigen::Index b = 0; b < r.eigen.controller_s.size(); ++b) {
        if (a == b) continue;
        const double d = std::max(std::abs(c.controller.first - r.eigen.controller_s(a)),
                                  std::abs(c.controller.second - r.eigen.controller_s(b)));
        if (d < best) {
          best = d;
          pair = complex_text(r.eigen.controller_s(a), 2) + ", " + complex_text(r.eigen.controller_s(b), 2);
        }
      }
    }
    os << pad(std::string(method_name(r.method)), 8)
       << pad(complex_text(c.controller.first, 2) + ", " + complex_text(c.controller.second, 2), 24) << pad(pair, 26)
       << pad(fixed(r.eigen.controller_radius, 4), 9) << pad(r.eigen.stable ? "yes" : "NO", 8)
       << pad(interval_text(r.robustness[0], 4), 18) << pad(interval_text(r.robustness[1], 4), 18)
       << interval_text(r.robustness[2], 4) << "\n";
  }
  os << "  intervals: where a root of the controller block crosses |z| = 1, exactly (polynomial_family.hpp); the scan and "
        "bisection agree";
  double worst = 0.0;
  for (const auto& r : sampled) {
    for (int i = 0; i < 3; ++i) {
      const StableInterval& e = r.robustness[static_cast<std::size_t>(i)];
      const StableInterval& b = r.robustness_check[static_cast<std::size_t>(i)];
      if (e.nominal_stable && b.nominal_stable) worst = std::max({worst, std::abs(e.lower - b.lower), std::abs(e.upper - b.upper)});
    }
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.1e", worst);
  os << " to " << text << "\n";
  return os.str();
}

std::string sweep_csv(const yaml::SweepSpec& spec, const std::vector<std::pair<double, AnalysisConfig>>& points) {
  std::ostringstream os;
  os << spec.name << ",method";
  for (int i = 1; i <= 4; ++i) os << ",lambda" << i << "_re,lambda" << i << "_im";
  os << ",max_real,stable\n";
  for (const auto& [value, config] : points) {
    for (Method m : kAllMethods) {
      const EigenAnalysis e = analyze_eigenvalues(compose_closed_loop(config.params, m));
      os << format_number(value) << "," << method_name(m);
      for (const auto& z : {e.model.first, e.model.second, e.controller.first, e.controller.second}) {
        os << "," << format_number(z.real()) << "," << format_number(z.imag());
      }
      os << "," << format_number(e.max_real_part) << "," << (e.stable ? 1 : 0) << "\n";
    }
  }
  return os.str();
}
// --robot: the arm's apparent mass along --axis at --at (apparent_mass: 1 / (u^T J H^-1 J^T u),
// the mass a force along u meets, every other direction free) as plant.mass, the config's
// damping and stiffness kept; the line that says so into `line`. False with errors named.
bool arm_plant_mass(const AnalyzeOptions& o, std::vector<yaml::Override>& overrides, std::string& line, ParamErrors& errors) {
  robot_files::RobotQuery query;
  query.source.model = o.robot;
  query.source.tip = o.tip;
  query.source.site = o.site;
  if (!o.at.empty()) query.at = parse_list(o.at, "--at", errors);
  query.task = o.axis;
  const robot_files::RobotQueryResult arm = errors.empty() ? robot_files::resolve_robot_query(query, "--")
                                                           : robot_files::RobotQueryResult{};
  errors.insert(errors.end(), arm.errors.begin(), arm.errors.end());
  if (errors.empty() && arm.axes.size() != 1) {
    errors.push_back({"--axis", "'" + o.axis + "'", "must be one axis: x, y, z, rx, ry or rz"});
  }
  for (const auto& ov : overrides) {
    if (ov.key == "plant.mass" || ov.key == "plant.gain") {
      errors.push_back({"--set " + ov.key, ov.value, "conflicts with --robot, which gives the plant's mass"});
    }
  }
  if (!errors.empty()) return false;
  RobotData d = arm.model->make_data();
  arm.model->compute(arm.q, JointVector::Zero(arm.model->joint_count()), d);
  const double mass = apparent_mass(d, axis_direction(arm.axes.axis(0)));
  std::string at = "q = [";
  for (int i = 0; i < arm.q.size(); ++i) at += (i ? ", " : "") + format_number(arm.q(i));
  at += "]";
  if (const double ratio = inertia_pivot_ratio(d); !(ratio >= kMinInertiaPivotRatio)) {
    errors.push_back({"--robot", "'" + o.robot + "'",
                      "has a singular joint-space inertia H at " + at + " (pivot ratio " + format_number(ratio) +
                          "): a joint moves no mass or inertia; give its links mass, or an armature"});
    return false;
  }
  if (!std::isfinite(mass)) {
    errors.push_back({"--axis", o.axis,
                      "the arm cannot move along " + o.axis + " at " + at + " (its Jacobian's row for " + o.axis + " is " +
                          format_number(axis_mobility(d, arm.axes.axis(0))) +
                          " of the rows of its kind): choose another axis or --at"});
    return false;
  }
  overrides.push_back({"plant.mass", format_number(mass)});
  line = "plant: " + o.robot + " along " + o.axis + " at " + at + ": plant.mass = " + format_number(mass) +
         (o.axis[0] == 'r' ? " kg m^2" : " kg") + " (1 / (u^T J H^-1 J^T u)); the config's plant damping and stiffness kept\n";
  return true;
}
}  // namespace

int run_analyze(const AnalyzeOptions& o) {
  ParamErrors errors;
  std::vector<yaml::Override> overrides;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) overrides.push_back(*parsed);
  }
  std::optional<yaml::SweepSpec> sweep;
  if (!o.sweep.empty()) {
    sweep = yaml::parse_sweep(o.sweep, errors);
    if (sweep && !yaml::sweepable(sweep->key)) {
      std::string hint = "must be eps_M, eps_B, eps_K or a numeric config key";
      if (auto guess = yaml::nearest(sweep->key, {"eps_M", "eps_B", "eps_K"})) hint += " (did you mean " + *guess + "?)";
      errors.push_back({"--sweep", "'" + o.sweep + "'", hint});
      sweep.reset();
    }
  }
  if (!o.csv_path.empty() && o.sweep.empty()) {
    errors.push_back({"--csv", "'" + o.csv_path + "'", "needs --sweep (the CSV holds the sweep)"});
  }
  refuse_outputs_over_inputs({{"--csv", o.csv_path}}, {{"--config", o.config_path}, {"--robot", o.robot}}, errors);

  // a real arm: its apparent mass along the axis at q, as the plant's mass
  std::string robot_line;
  if (!o.robot.empty() && !arm_plant_mass(o, overrides, robot_line, errors)) return report_errors(errors);

  const auto source = o.config_path.empty() ? yaml::AnalysisConfigSource::builtin()
                                            : yaml::AnalysisConfigSource::from_file(o.config_path);
  const std::string origin = o.config_path.empty() ? "built-in paper example (Sec. 3.5)" : o.config_path;
  const yaml::LoadResult loaded = source.load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);

  if (o.print_config) {
    std::cout << yaml::to_yaml(loaded.config);
    return kExitOk;
  }

  // every sweep point is loaded and validated before anything is written
  std::vector<std::pair<double, AnalysisConfig>> points;
  if (sweep) {
    points = yaml::load_sweep(source, overrides, *sweep, errors);
    if (!errors.empty()) return report_errors(errors);
  }

  SampledSettings sampling;
  sampling.period = o.period;
  sampling.delay = o.delay;
  if (o.sampled) {
    const ParamErrors bad = validate(sampling, "--");
    if (!bad.empty()) return report_errors(bad);
  }

  const AnalysisReport report = analyze(loaded.config);
  const std::array<SampledMethodReport, 3> sampled =
      o.sampled ? analyze_sampled(loaded.config.params, loaded.config.robustness, sampling) : std::array<SampledMethodReport, 3>{};
  if (sweep) {
    const std::string csv = sweep_csv(*sweep, points);
    if (o.csv_path.empty()) {
      std::cout << csv;
      return kExitOk;
    }
    if (const std::string why = write_whole_file(o.csv_path, csv); !why.empty()) {
      return report_write_failure("--csv", o.csv_path, why);
    }
    std::cerr << "impctl: wrote " << o.csv_path << " (" << points.size() * kAllMethods.size() << " rows)\n";
  }
  if (o.json) {
    nlohmann::json j = to_json(report, loaded.config);
    if (o.sampled) j["sampled"] = to_json(sampled, sampling);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << robot_line << table(report, loaded.config, origin);
    if (o.sampled) std::cout << sampled_table(report, sampled, sampling);
  }
  return kExitOk;
}

}  // namespace impctl::app
