// impctl simulate: the planar contact task of Sec. 5 under DB-IC, PB-IC and IM-IC.

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "impctl/json/scene_json.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "output.hpp"

namespace impctl::app {

namespace {

// the columns from the run's scene: q_<joint>, qdot_<joint>, tau_<joint> for each joint of the
// true arm, and for each task axis a: a, adot, a_model, a0, Fa, ref_a, Fa_measured
std::string csv_header(const nlohmann::json& scene) {
  std::vector<std::string> joints, axes;
  for (const auto& j : scene["robot"]["joints"]) joints.push_back(j.get<std::string>());
  for (const auto& a : scene["task_axes"]) axes.push_back(a.get<std::string>());
  std::string h = "method,t";
  const auto each = [&](const std::vector<std::string>& names, const std::string& before, const std::string& after) {
    for (const auto& n : names) h += "," + before + n + after;
  };
  each(joints, "q_", "");
  each(joints, "qdot_", "");
  each(axes, "", "");
  each(axes, "", "dot");
  each(axes, "", "_model");
  each(axes, "", "0");
  each(axes, "F", "");
  each(joints, "tau_", "");
  each(axes, "ref_", "");
  h += ",in_contact";
  each(axes, "F", "_measured");
  return h + ",holding,fault\n";
}

// the rows in csv_header's order; the vectors' sizes are the arm's and the task's
void csv_rows(std::ostringstream& os, Method m, const SimulationResult& r) {
  const auto n = [](double v) { return format_number(v); };
  const auto each = [&](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) os << "," << n(v(i));
  };
  for (const auto& s : r.samples) {
    os << method_name(m) << "," << n(s.t);
    each(s.q);
    each(s.qdot);
    each(s.x);
    each(s.xdot);
    each(s.x_model);
    each(s.x0);
    each(s.force);
    each(s.tau);
    each(s.reference);
    os << "," << (s.in_contact ? 1 : 0);
    each(s.force_measured);
    os << "," << (s.guard.holding ? 1 : 0) << "," << fault_name(s.guard.fault) << "\n";
  }
}

std::string row(const std::string& name, const RunMetrics& m) {
  char line[256];
  std::snprintf(line, sizeof(line), "%-7s %-13s %-14s %-8d %-12s %-10s %-11s %s\n", name.c_str(),
                fixed(1e3 * m.rms_impedance_error, 3).c_str(), fixed(1e3 * m.peak_impedance_error, 3).c_str(),
                m.contact_losses, fixed(m.time_out_of_contact, 3).c_str(), fixed(m.peak_force, 1).c_str(),
                fixed(m.steady_force, 1).c_str(), m.status.c_str());
  return line;
}

}  // namespace

int run_simulate(const SimulateOptions& o) {
  if (o.list_keys) {
    for (const auto& f : yaml::scenario_fields()) {
      std::cout << f.key << (f.unit.empty() ? "" : " [" + f.unit + "]") << ": " << f.description << "\n";
    }
    return kExitOk;
  }
  ParamErrors errors;
  if (o.scenario_path.empty()) {
    errors.push_back({"scenario", "(missing)", "required: a scenario YAML file, e.g. configs/paper-2d-nominal.yaml"});
    return report_errors(errors);
  }
  std::vector<yaml::Override> overrides;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) overrides.push_back(*parsed);
  }
  std::vector<Method> methods;
  if (o.controller == "all") {
    methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(o.controller)) {
    methods.push_back(*m);
  } else {
    errors.push_back({"--controller", "'" + o.controller + "'", "must be one of db, pb, im, all"});
  }
  const yaml::ScenarioLoadResult loaded = yaml::ScenarioSource::from_file(o.scenario_path).load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);
  const PlanarScenario& s = loaded.scenario;

  if (o.print_config) {
    std::cout << yaml::to_yaml(s);
    return kExitOk;
  }

  std::vector<std::pair<Method, SimulationResult>> runs;
  for (Method m : methods) runs.emplace_back(m, run_planar(s, m));

  if (!o.csv_path.empty()) {
    std::ostringstream csv;
    csv << csv_header(scene_json(s));
    for (const auto& [m, r] : runs) csv_rows(csv, m, r);
    if (const std::string why = write_file_atomically(o.csv_path, csv.str()); !why.empty()) {
      return report_errors({{"--csv", "'" + o.csv_path + "'", why}});
    }
  }

  if (o.json) {
    nlohmann::json out_runs = nlohmann::json::array();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      out_runs.push_back({{"method", std::string(method_name(runs[i].first))},
                          {"key", std::string(method_key(runs[i].first))},
                          {"samples", runs[i].second.samples.size()},
                          {"metrics", to_json(runs[i].second.metrics)}});
    }
    std::cout << nlohmann::json{{"impctl", version_json()},
                                {"schema", "impctl.simulate/1"},
                                {"scenario_file", o.scenario_path},
                                {"scenario_yaml", yaml::to_yaml(s)},
                                {"scene", scene_json(s)},
                                {"runs", out_runs}}
                     .dump(2)
              << "\n";
    return kExitOk;
  }

  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): planar contact task (Valency & Zacksenhouse 2003, Sec. 5)\n";
  // the arm: the closed forms' end load, or the robot model files
  const auto arm = [](const PlanarTwoLinkParams& p, const RobotFileName& f) {
    return f.model.empty() ? format_number(p.end_mass) + " kg" : f.model;
  };
  const std::string label = s.robot_file.model.empty() ? "end load " : "arm ";
  os << "scenario: " << o.scenario_path << "   wall K_e = " << format_number(s.wall.stiffness) << " N/m   " << label
     << arm(s.robot, s.robot_file) << " (controllers believe " << arm(s.controller_model, s.controller_file)
     << ")   dt = " << format_number(s.simulation.control_period) << " s   delay " << s.simulation.computation_delay
     << "\n\n";
  os << "method  rms err [mm]  peak err [mm]  losses   time out [s] peak F [N] steady F [N] status\n";
  if (!runs.empty()) {
    const RunMetrics& first = runs.front().second.metrics;
    char line[256];
    std::snprintf(line, sizeof(line), "%-7s %-13s %-14s %-8d %-12s %-10s %-11s %s\n", "model", "-", "-",
                  first.model_contact_losses, "-", fixed(first.model_peak_force, 1).c_str(),
                  fixed(first.model_steady_force, 1).c_str(), "the ideal impedance against the wall (Fig. 5)");
    os << line;
  }
  for (const auto& [m, r] : runs) os << row(std::string(method_name(m)), r.metrics);
  os << "  err: |x - x_model| of the end effector;  losses: contact -> free while x_0 is inside the wall\n";
  if (s.guard_enabled || s.fault.kind != SensorFaultKind::kNone) {
    os << "guard " << (s.guard_enabled ? "on" : "off") << ", injected fault: " << sensor_fault_key(s.fault.kind);
    if (s.fault.kind != SensorFaultKind::kNone) os << " at " << format_number(s.fault.time) << " s";
    os << "\n";
    for (const auto& [m, r] : runs) {
      const RunMetrics& g = r.metrics;
      char line[256];
      std::snprintf(line, sizeof(line), "  %-6s fault %-26s held %5d cycles  torque-limited %5d  rate-limited %5d  peak |tau| %s N m\n",
                    method_name(m).data(), g.fault == "none" ? "none" : (g.fault + " at " + fixed(g.fault_at, 3) + " s").c_str(),
                    g.held_cycles, g.torque_limited_cycles, g.rate_limited_cycles, fixed(g.peak_torque, 1).c_str());
      os << line;
    }
  }
  if (!o.csv_path.empty()) os << "time series: " << o.csv_path << "\n";
  std::cout << os.str();
  return kExitOk;
}

}  // namespace impctl::app
