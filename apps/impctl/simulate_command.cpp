// impctl simulate: the planar contact task of Sec. 5 under DB-IC, PB-IC and IM-IC.

#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <atomic>
#include <cstdio>

#include "commands.hpp"
#include "plants.hpp"
#include "run_control.hpp"
#include "impctl/json/scene_json.hpp"
#include "impctl/json/simulate_json.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/robot_scenario_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "output.hpp"
#include "output_file.hpp"

namespace impctl::app {

namespace {

// what a loss is, under every table (run_metrics.hpp, docs/simulation.md)
constexpr const char* kLossesLegend = "losses: contact -> free while x_0 holds its full depth in the wall";

// the columns: q_<joint>, qdot_<joint>, tau_<joint> for each joint of the true arm, and for each
// task axis a: a, adot, a_model, a0, Fa, ref_a, Fa_measured (a rotational axis' a is its
// component of the rotation vector log(R_WE) [rad], Fa a moment [N m])
std::string csv_header(const std::vector<std::string>& joints, const std::vector<std::string>& axes) {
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

// one row in csv_header's order; the vectors' sizes are the arm's and the task's
void csv_row(std::ostream& os, Method m, const SimulationSample& s) {
  const auto n = [](double v) { return format_number(v); };
  const auto each = [&](const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) os << "," << n(v(i));
  };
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

// The time series written as the runs go (constant memory), through an OutputFile: into a
// temporary file beside the requested one that is renamed over it only when every run is
// complete and every byte written (output_file.hpp).
class CsvSeries final : public SampleObserver {
 public:
  CsvSeries(const std::string& path, const std::string& header) {
    if (path.empty()) return;
    out_.emplace(path);
    out_->write(header);
  }
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  SampleObserver* observer() { return out_ ? this : nullptr; }
  /// "" or why the file cannot be written (known before any run: it could not be created)
  std::string open_error() const { return out_ ? out_->error() : std::string(); }
  void set_method(Method m) { method_ = m; }
  void on_sample(const SimulationSample& sample) override {
    row_.str(std::string());
    csv_row(row_, method_, sample);
    out_->write(row_.view());
  }
  /// "" or why the file could not be written
  std::string commit() { return out_ ? out_->commit() : std::string(); }

 private:
  std::optional<OutputFile> out_;
  std::ostringstream row_;
  Method method_ = Method::kDynamicsBased;
};

// The runs of one command: streamed (no samples kept), shown by a progress bar beyond 2 s, and
// stopped by Ctrl-C; false when interrupted (the message printed, nothing written).
template <typename RunOne>
bool run_methods(const std::vector<Method>& methods, double steps_per_run, CsvSeries& csv, RunOne run_one,
                 std::vector<std::pair<Method, SimulationResult>>& runs) {
  std::atomic<std::int64_t> steps{0};
  RunOptions options;
  options.keep_samples = false;
  options.observer = csv.observer();
  options.stop = &stop_requested();
  options.plant_steps_done = &steps;
  const ProgressBar bar("simulate", steps_per_run * static_cast<double>(methods.size()),
                        [&] { return static_cast<double>(steps.load()); });
  for (Method m : methods) {
    csv.set_method(m);
    SimulationResult r = run_one(m, options);
    if (r.stopped) {
      std::cerr << "impctl: interrupted: " << method_name(m) << " " << r.metrics.status << "; "
                << runs.size() << " of " << methods.size() << " runs were complete; nothing was written\n";
      return false;
    }
    runs.emplace_back(m, std::move(r));
  }
  return true;
}

// the planar run's scene names the joints and the axes
std::string csv_header(const nlohmann::json& scene) {
  std::vector<std::string> joints, axes;
  for (const auto& j : scene["robot"]["joints"]) joints.push_back(j.get<std::string>());
  for (const auto& a : scene["task_axes"]) axes.push_back(a.get<std::string>());
  return csv_header(joints, axes);
}

std::string row(const std::string& name, const RunMetrics& m) {
  char line[256];
  std::snprintf(line, sizeof(line), "%-7s %-13s %-14s %-8d %-12s %-10s %-11s %s\n", name.c_str(),
                fixed(1e3 * m.rms_impedance_error, 3).c_str(), fixed(1e3 * m.peak_impedance_error, 3).c_str(),
                m.contact_losses, fixed(m.time_out_of_contact, 3).c_str(), fixed(m.peak_force, 1).c_str(),
                fixed(m.steady_force, 1).c_str(), m.status.c_str());
  return line;
}

// the arm's table: the scenario's line, the ideal model's row and each method's (with the
// orientation's error), the IK's and the guard's counters
std::string robot_text(const SimulateOptions& o, const RobotScenario& s, const Plant* plant,
                       const std::vector<std::pair<Method, SimulationResult>>& runs) {
  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): wall-and-slide contact task on " << s.robot_file.model
     << " (" << s.robot_model->joint_count() << " joints), task " << s.axes.to_string() << "\n";
  os << "scenario: " << o.scenario_path << "   wall K_e = " << format_number(s.wall.stiffness) << " N/m   tool "
     << format_number(s.tool.mass) << " kg (controllers believe " << format_number(s.controller_tool.mass)
     << " kg)   dt = " << format_number(s.simulation.control_period) << " s   guard "
     << (s.guard_enabled ? "on" : "off");
  if (s.fault.kind != SensorFaultKind::kNone) {
    os << "   injected fault: " << sensor_fault_key(s.fault.kind) << " at " << format_number(s.fault.time) << " s";
  }
  os << "\n";
  if (plant) os << "plant: " << plant->description() << "\n";
  os << "\n";
  os << "method  rms err [mm]  peak err [mm]  rms rot [mrad] losses  peak F [N] steady F [N] status\n";
  if (!runs.empty()) {
    const RunMetrics& first = runs.front().second.metrics;
    char line[256];
    std::snprintf(line, sizeof(line), "%-7s %-13s %-14s %-14s %-7d %-10s %-11s %s\n", "model", "-", "-", "-",
                  first.model_contact_losses, fixed(first.model_peak_force, 1).c_str(),
                  fixed(first.model_steady_force, 1).c_str(), "the ideal impedance against the wall");
    os << line;
  }
  for (const auto& [m, r] : runs) {
    const RunMetrics& g = r.metrics;
    char line[256];
    std::snprintf(line, sizeof(line), "%-7s %-13s %-14s %-14s %-7d %-10s %-11s %s\n", method_name(m).data(),
                  fixed(1e3 * g.rms_impedance_error, 3).c_str(), fixed(1e3 * g.peak_impedance_error, 3).c_str(),
                  s.axes.has_orientation() ? fixed(1e3 * g.rms_orientation_error, 3).c_str() : "-", g.contact_losses,
                  fixed(g.peak_force, 1).c_str(), fixed(g.steady_force, 1).c_str(), g.status.c_str());
    os << line;
  }
  os << "  err: |p - p_model|;  rot: |log(R R_model^T)|;  F: |F_int| on the task's axes (the wall's force, at E)\n"
     << "  " << kLossesLegend << "\n";
  for (const auto& [m, r] : runs) {
    const RunMetrics& g = r.metrics;
    std::string line;
    if (m != Method::kDynamicsBased) {
      line = "Eq. 19 IK: " + fixed(g.mean_ik_iterations, 2) + " DLS iterations per cycle (max " +
             std::to_string(g.max_ik_iterations) + "), " + std::to_string(g.ik_failed_cycles) + " cycles not converged";
    }
    if (s.guard_enabled) {
      line += (line.empty() ? "" : ";  ") + std::string("guard: fault ") + g.fault + ", " +
              std::to_string(g.rate_limited_cycles) + " cycles torque-rate limited";
    }
    if (!line.empty()) os << "  " << method_name(m) << " " << line << "\n";
  }
  if (!o.csv_path.empty()) os << "time series: " << o.csv_path << "\n";
  return os.str();
}

// a contact task for any arm (robot_scenario.hpp): the same outputs, with the orientation's error
int run_simulate_robot(const SimulateOptions& o, const std::string& text, const std::vector<yaml::Override>& overrides,
                       const std::vector<Method>& methods) {
  const yaml::RobotScenarioLoadResult loaded = yaml::load_robot_scenario(text, o.scenario_path, overrides);
  if (!loaded.errors.empty()) return report_errors(loaded.errors);
  const RobotScenario& s = loaded.scenario;
  if (o.print_config) {
    std::cout << yaml::to_yaml(s);
    return kExitOk;
  }
  ParamErrors errors;
  refuse_outputs_over_inputs({{"--csv", o.csv_path}},
                             {{"scenario", o.scenario_path}, {"robot.model", s.robot_file.model},
                              {"robot.mjcf", s.mujoco_file.model}, {"controller_model.model", s.controller_file.model}},
                             errors);
  if (!errors.empty()) return report_errors(errors);
  std::unique_ptr<Plant> plant;
  if (o.plant == "mujoco" && !(plant = make_mujoco_plant(nullptr, &s, errors))) return report_errors(errors);
  std::vector<std::string> joints, axes;
  for (const auto& j : s.robot_model->joints()) joints.push_back(j.name);
  for (int i = 0; i < s.axes.size(); ++i) axes.emplace_back(task_axis_name(s.axes.axis(i)));
  CsvSeries csv(o.csv_path, csv_header(joints, axes));
  if (const std::string why = csv.open_error(); !why.empty()) return report_write_failure("--csv", o.csv_path, why);
  std::vector<std::pair<Method, SimulationResult>> runs;
  const auto one = [&](Method m, const RunOptions& options) { return run_robot_scenario(s, m, options, plant.get()); };
  if (!run_methods(methods, s.simulation.plant_steps(), csv, one, runs)) return interrupted_status();
  if (const std::string why = csv.commit(); !why.empty()) return report_write_failure("--csv", o.csv_path, why);
  if (o.json) {
    std::cout << simulate_json(o.scenario_path, yaml::to_yaml(s), {{"task_axes", s.axes.to_string()}}, runs, o.plant)
                     .dump(2)
              << "\n";
    return kExitOk;
  }
  std::cout << robot_text(o, s, plant.get(), runs);
  return kExitOk;
}

// the planar task's table: the scenario's line, the ideal model's row and each method's, and the
// guard's and the injected fault's counters
std::string planar_text(const SimulateOptions& o, const PlanarScenario& s, const Plant* plant,
                        const std::vector<std::pair<Method, SimulationResult>>& runs) {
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
     << "\n";
  if (plant) os << "plant: " << plant->description() << "\n";
  os << "\n";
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
  os << "  err: |x - x_model| of the end effector;  " << kLossesLegend << "\n";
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
  return os.str();
}

void list_keys() {
  for (const auto& f : yaml::scenario_fields()) {
    std::cout << f.key << (f.unit.empty() ? "" : " [" + f.unit + "]") << ": " << f.description << "\n";
  }
  std::cout << "\n# a scenario that gives task.axes: the contact task for any arm (configs/panda-wall.yaml)\n";
  for (const auto& f : yaml::robot_scenario_fields()) {
    std::cout << f.key << (f.unit.empty() ? "" : " [" + f.unit + "]") << ": " << f.description << "\n";
  }
}

}  // namespace

int run_simulate(const SimulateOptions& o) {
  if (o.list_keys) {
    list_keys();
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
  if (!plant_engine_known(o.plant)) errors.push_back({"--plant", "'" + o.plant + "'", "must be builtin or mujoco"});
  {
    // a file that gives task.axes is a contact task for any arm: its own loader's errors join the
    // options' (not the planar loader's, which would call every key of it unknown)
    ParamErrors read_errors;
    const std::optional<std::string> text = yaml::read_scenario_text(o.scenario_path, read_errors);
    if (text && yaml::is_robot_scenario(*text)) {
      if (errors.empty()) return run_simulate_robot(o, *text, overrides, methods);
      const yaml::RobotScenarioLoadResult loaded = yaml::load_robot_scenario(*text, o.scenario_path, overrides);
      errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
      return report_errors(errors);
    }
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

  refuse_outputs_over_inputs({{"--csv", o.csv_path}},
                             {{"scenario", o.scenario_path}, {"robot.model", s.robot_file.model},
                              {"controller_model.model", s.controller_file.model}},
                             errors);
  if (!errors.empty()) return report_errors(errors);
  std::unique_ptr<Plant> plant;
  if (o.plant == "mujoco" && !(plant = make_mujoco_plant(&s, nullptr, errors))) return report_errors(errors);
  CsvSeries csv(o.csv_path, csv_header(scene_json(s)));
  if (const std::string why = csv.open_error(); !why.empty()) return report_write_failure("--csv", o.csv_path, why);
  std::vector<std::pair<Method, SimulationResult>> runs;
  const auto one = [&](Method m, const RunOptions& options) { return run_planar(s, m, options, plant.get()); };
  if (!run_methods(methods, s.simulation.plant_steps(), csv, one, runs)) return interrupted_status();
  if (const std::string why = csv.commit(); !why.empty()) return report_write_failure("--csv", o.csv_path, why);

  if (o.json) {
    std::cout << simulate_json(o.scenario_path, yaml::to_yaml(s), {{"scene", scene_json(s)}}, runs, o.plant).dump(2)
              << "\n";
    return kExitOk;
  }

  std::cout << planar_text(o, s, plant.get(), runs);
  return kExitOk;
}

}  // namespace impctl::app
