// impctl simulate: a contact scenario (the paper's planar task of Sec. 5, the Panda's, any arm's)
// under DB-IC, PB-IC and IM-IC.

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
#include "impctl/yaml/scenario_config.hpp"
#include "output.hpp"
#include "output_file.hpp"
#include "scenario_inputs.hpp"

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
  each(s.x_ideal);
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

// the scenario's lines: the arm and the task, the wall, the tools, the period, the guard, the
// injected fault and the plant
std::string scenario_lines(const SimulateOptions& o, const RobotScenario& s, const Plant* plant) {
  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): wall-and-slide contact task on " << s.robot_file.model
     << " (" << s.robot_model->joint_count() << " joints), task " << s.axes.to_string() << "\n";
  os << "scenario: " << o.scenario_path << "   wall K_e = " << format_number(s.wall.stiffness) << " N/m";
  if (const PlanarTwoLinkParams* arm = two_link_params(s.robot_model.get())) {
    const RobotModel* belief = s.controller_robot_model ? s.controller_robot_model.get() : s.robot_model.get();
    const PlanarTwoLinkParams* believed = two_link_params(belief);
    os << "   end load " << format_number(arm->end_mass) << " kg (controllers believe "
       << (believed ? format_number(believed->end_mass) + " kg" : s.controller_file.model) << ")";
  }
  if (s.tool.mass > 0.0 || s.controller_tool.mass > 0.0) {
    os << "   tool " << format_number(s.tool.mass) << " kg (controllers believe " << format_number(s.controller_tool.mass)
       << " kg)";
  }
  os << "   dt = " << format_number(s.simulation.control_period) << " s   delay " << s.simulation.computation_delay
     << "   guard " << (s.guard_enabled ? "on" : "off");
  if (s.fault.kind != SensorFaultKind::kNone) {
    os << "   injected fault: " << sensor_fault_key(s.fault.kind) << " at " << format_number(s.fault.time) << " s";
  }
  os << "\n";
  if (plant) os << "plant: " << plant->description() << "\n";
  return os.str();
}

// one row of the metrics table; `rot`: with the orientation's column
std::string metrics_row(bool rot, const std::string& name, const std::string& rms, const std::string& peak,
                        const std::string& rms_rot, int losses, const std::string& out, double peak_f, double steady_f,
                        const std::string& status) {
  char text[320];
  std::snprintf(text, sizeof(text), "%-7s %-13s %-14s ", name.c_str(), rms.c_str(), peak.c_str());
  std::string line = text;
  if (rot) {
    std::snprintf(text, sizeof(text), "%-14s ", rms_rot.c_str());
    line += text;
  }
  std::snprintf(text, sizeof(text), "%-8d %-12s %-10s %-11s %s\n", losses, out.c_str(), fixed(peak_f, 1).c_str(),
                fixed(steady_f, 1).c_str(), status.c_str());
  return line + text;
}

// the metrics table: the ideal model's row and each method's (the orientation's error for a task
// with orientation)
std::string metrics_table(const RobotScenario& s, const std::vector<std::pair<Method, SimulationResult>>& runs) {
  const bool rot = s.axes.has_orientation();
  std::string os = std::string("method  rms err [mm]  peak err [mm]  ") + (rot ? "rms rot [mrad] " : "") +
                   "losses   time out [s] peak F [N] steady F [N] status\n";
  if (!runs.empty()) {
    const RunMetrics& first = runs.front().second.metrics;
    os += metrics_row(rot, "ideal", "-", "-", "-", first.ideal_contact_losses, "-", first.ideal_peak_force,
                      first.ideal_steady_force, "the ideal impedance against the wall");
  }
  for (const auto& [m, r] : runs) {
    const RunMetrics& g = r.metrics;
    os += metrics_row(rot, std::string(method_name(m)), fixed(1e3 * g.rms_impedance_error, 3),
                      fixed(1e3 * g.peak_impedance_error, 3), fixed(1e3 * g.rms_orientation_error, 3), g.contact_losses,
                      fixed(g.time_out_of_contact, 3), g.peak_force, g.steady_force, g.status);
  }
  os += std::string("  err: |p - p_model| of the end effector;  ") + (rot ? "rot: |log(R R_model^T)|;  " : "") +
        "F: |F_int| on the task's axes (the wall's force, at E)\n  " + kLossesLegend + "\n";
  return os;
}

// the IK's counters (PB-IC, IM-IC), and the guard's and the injected fault's
std::string counter_lines(const RobotScenario& s, const std::vector<std::pair<Method, SimulationResult>>& runs) {
  std::ostringstream os;
  for (const auto& [m, r] : runs) {
    const RunMetrics& g = r.metrics;
    if (m == Method::kDynamicsBased) continue;
    os << "  " << method_name(m) << " Eq. 19 IK: " << fixed(g.mean_ik_iterations, 2) << " DLS iterations per cycle (max "
       << g.max_ik_iterations << "), " << g.ik_failed_cycles << " cycles not converged\n";
  }
  if (!s.guard_enabled && s.fault.kind == SensorFaultKind::kNone) return os.str();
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
  return os.str();
}

// the runs of a loaded scenario: the plant, the CSV as the runs go, then the JSON or the text
int run_scenario(const SimulateOptions& o, const RobotScenario& s, const std::vector<Method>& methods) {
  ParamErrors errors;
  NamedPaths inputs = scenario_inputs("scenario", o.scenario_path);
  inputs.insert(inputs.end(), {{"robot.model", s.robot_file.model}, {"robot.mjcf", s.mujoco_file.model},
                               {"controller_model.model", s.controller_file.model}});
  refuse_outputs_over_inputs({{"--csv", o.csv_path}}, inputs, errors);
  if (!errors.empty()) return report_errors(errors);
  std::unique_ptr<Plant> plant;
  if (o.plant == "mujoco" && !(plant = make_mujoco_plant(s, errors))) return report_errors(errors);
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
    const nlohmann::json context = {{"scene", scene_json(s)}, {"task_axes", s.axes.to_string()}};
    std::cout << simulate_json(o.scenario_path, yaml::to_yaml(s), context, runs, o.plant).dump(2) << "\n";
    return kExitOk;
  }
  std::cout << scenario_lines(o, s, plant.get()) << "\n" << metrics_table(s, runs) << counter_lines(s, runs);
  if (!o.csv_path.empty()) std::cout << "time series: " << o.csv_path << "\n";
  return kExitOk;
}

void list_keys() {
  for (const auto& f : yaml::scenario_fields()) {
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
  const yaml::ScenarioLoadResult loaded = yaml::ScenarioSource::from_file(o.scenario_path).load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) return report_errors(errors);
  report_warnings(loaded.warnings);
  const RobotScenario& s = loaded.scenario;
  if (o.print_config) {
    std::cout << yaml::to_yaml(s);
    return kExitOk;
  }
  return run_scenario(o, s, methods);
}

}  // namespace impctl::app
