#include "impctl/yaml/scenario_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/robot_files/robot_query.hpp"
#include "impctl/sim/run_metrics.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace impctl::yaml {

using analysis1d::NormalProblem;

namespace {

// per sample: the true arm's apparent mass along u at the sample's q (apparent_mass; NaN ones
// skipped) into the range, and every stride-th counted q into the configurations
class ApparentMassAlongRun final : public SampleObserver {
 public:
  ApparentMassAlongRun(const RobotModel& plant, const Eigen::Vector3d& u, long stride, NormalRun& out)
      : plant_(plant), stride_(stride), out_(out), data_(plant.make_data()), at_rest_(JointVector::Zero(plant.joint_count())) {
    e_ << u, Eigen::Vector3d::Zero();
  }
  void on_sample(const SimulationSample& s) override {
    plant_.compute(s.q, at_rest_, data_);
    const long before = out_.problem.mass.count;
    if (!out_.problem.mass.add(apparent_mass(data_, e_))) return;
    if (before % stride_ == 0) out_.configurations.push_back(s.q);
  }

 private:
  const RobotModel& plant_;
  SpatialVector e_;
  long stride_;
  NormalRun& out_;
  RobotData data_;
  JointVector at_rest_;
};

// the scenario's impedance along u (in W): u^T M u for M, B, K; an error for a matrix that does
// not have u as an eigenvector (a 1-D loop along u needs it)
double along_normal(const TaskMatrix& matrix_c, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& u,
                    const char* key, ParamErrors& errors) {
  const Eigen::Matrix3d m = rotation * matrix_c * rotation.transpose();
  const double value = u.dot(m * u);
  if ((m * u - value * u).norm() > 1e-9 * std::max(1.0, m.norm())) {
    errors.push_back({key, "a matrix that couples the wall's normal to the other axes",
                      "must have the wall's normal as an eigenvector for tune --scenario (the 1-D loop along it)"});
  }
  return value;
}

// the scenario, and what the problem needs of it
bool load_scenario(const std::string& path, const std::vector<Override>& sets, std::optional<RobotScenario>& s,
                   NormalRun& out, ParamErrors& errors) {
  ScenarioLoadResult r = ScenarioSource::from_file(path).load(sets);
  errors.insert(errors.end(), r.errors.begin(), r.errors.end());
  if (!r.ok()) return false;
  s = std::move(r.scenario);
  NormalProblem& p = out.problem;
  p.scenario = path;
  p.normal = s->wall.normal;
  p.period = s->simulation.control_period;
  p.delay = s->simulation.computation_delay;
  p.pb_scheme = s->pb_scheme;
  p.im_scheme = s->im_scheme;
  out.plant = scenario_plant(*s);
  p.arm = s->robot_file.model;
  // the task's translations in a 3 x 3 block of W's axes (an axis the task leaves out: 1)
  TaskMatrix mass = TaskMatrix::Identity(3, 3), damping = mass, stiffness = mass;
  const TaskAxes& axes = s->axes;
  for (int i = 0; i < axes.size(); ++i) {
    for (int j = 0; j < axes.size(); ++j) {
      if (axes.row(i) >= 3 || axes.row(j) >= 3) continue;
      mass(axes.row(i), axes.row(j)) = s->impedance.mass(i, j);
      damping(axes.row(i), axes.row(j)) = s->impedance.damping(i, j);
      stiffness(axes.row(i), axes.row(j)) = s->impedance.stiffness(i, j);
    }
  }
  const Eigen::Matrix3d& rotation = s->impedance.compliance_rotation;
  p.impedance_mass = along_normal(mass, rotation, p.normal, "impedance.mass", errors);
  p.impedance_damping = along_normal(damping, rotation, p.normal, "impedance.damping", errors);
  p.impedance_stiffness = along_normal(stiffness, rotation, p.normal, "impedance.stiffness", errors);
  return errors.empty();
}

// the CSV's cells of `row` by the header's names (the sweep's columns, none quoted but status
// and fault)
std::map<std::string, std::string> csv_cells(const std::string& header, const std::string& row) {
  std::map<std::string, std::string> cells;
  std::vector<std::string> names, values;
  std::string cell;
  std::istringstream h(header);
  while (std::getline(h, cell, ',')) names.push_back(cell);
  bool quoted = false;
  cell.clear();
  for (char c : row) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      values.push_back(cell);
      cell.clear();
    } else if (c != '\n') {
      cell += c;
    }
  }
  values.push_back(cell);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) cells[names[i]] = values[i];
  return cells;
}

// a row's run stayed (not diverged; a far or faulted run still stayed)
bool stable_row(std::map<std::string, std::string>& c) { return ran_to_the_end(c["status"]) && c["diverged"] == "0"; }

// one validation row into its method's verdict
void count_row(std::map<std::string, std::string>& c, double contact_tolerance, analysis1d::ValidationVerdict& v) {
  ++v.runs;
  const bool stable = stable_row(c);
  const double model_time = stable ? std::stod(c["model_contact_time"]) : 0.0;
  const double miss = stable ? std::stod(c["time_out_of_model_contact"]) / std::max(model_time, 1e-300) : 1.0;
  const bool contact = stable && model_time > 0.0 && miss <= contact_tolerance;
  v.stable += stable ? 1 : 0;
  v.passed += contact ? 1 : 0;
  if (!contact && v.first_failure.empty()) {
    char scale[32];
    std::snprintf(scale, sizeof(scale), "%.6g", std::stod(c["controller_model.inertia_scale"]));
    char percent[32];
    std::snprintf(percent, sizeof(percent), "%.1f", 100.0 * miss);
    v.first_failure = std::string("inertia_scale ") + scale + ": " +
                      (!stable ? "status " + c["status"]
                               : model_time > 0.0 ? std::string("out of the model's contact ") + percent + " % of its time"
                                                  : std::string("the ideal model never touches the wall"));
  }
  if (stable) {
    v.worst_miss = std::max(v.worst_miss, miss);
    v.most_losses = std::max(v.most_losses, std::stoi(c["contact_losses"]));
    v.model_losses = std::max(v.model_losses, std::stoi(c["model_contact_losses"]));
    v.worst_rms = std::max(v.worst_rms, std::stod(c["rms_impedance_error"]));
    v.worst_peak_force = std::max(v.worst_peak_force, std::stod(c["peak_force"]));
  }
}

// a sweep of the scenario over controller_model.inertia_scale in [lo, hi] at `count` values,
// every method; its rows in point order as far as it got
struct SweepRun {
  std::unique_ptr<ScenarioSweep> sweep;
  std::vector<std::string> rows;  // 3 per point
  long done = 0;                  // points run
};

SweepRun sweep_inertia_scale(const ContactTuningRequest& r, const std::vector<Override>& sets, double lo, double hi,
                             int count, const std::string& what, const std::atomic<bool>* stop,
                             const SweepWatch& watch, ParamErrors& errors) {
  ScenarioSweepSpec spec;
  spec.scenario_path = r.scenario_path;
  spec.sets = sets;
  SweepSpec axis;
  axis.name = axis.key = "controller_model.inertia_scale";
  axis.start = lo;
  axis.stop = hi;
  axis.count = count;
  spec.grid.push_back(axis);
  spec.methods.assign(kAllMethods.begin(), kAllMethods.end());
  SweepRun out;
  out.sweep = ScenarioSweep::make(spec, errors);
  if (!out.sweep) return out;
  out.rows.resize(static_cast<std::size_t>(out.sweep->runs()));
  SweepProgress progress;
  const std::shared_ptr<void> watching =
      watch ? watch(what, out.sweep->plant_steps_per_run() * static_cast<double>(out.sweep->runs()), progress) : nullptr;
  out.done = run_sweep(
      *out.sweep, 0, out.sweep->points(), sweep_threads(r.jobs, count),
      [&](long index, const std::vector<std::string>& point_rows) {
        for (std::size_t m = 0; m < point_rows.size(); ++m) out.rows[static_cast<std::size_t>(index) * 3 + m] = point_rows[m];
      },
      stop, &progress);
  return out;
}

std::string header_names(const ScenarioSweep& sweep) { return sweep.header().substr(0, sweep.header().size() - 1); }

// each method's rms_impedance_error at inertia_scale 1 with `sets` (NaN: not ok, or not run)
std::vector<double> nominal_rms(const ContactTuningRequest& r, const std::vector<Override>& sets, bool& complete,
                                const std::atomic<bool>* stop, const SweepWatch& watch, ParamErrors& errors) {
  std::vector<double> rms(3, std::numeric_limits<double>::quiet_NaN());
  if (!complete) return rms;
  SweepRun one = sweep_inertia_scale(r, sets, 1.0, 1.0, 1, "nominal", stop, watch, errors);
  if (!one.sweep) return rms;
  if (one.done < 1) {
    complete = false;
    return rms;
  }
  for (std::size_t m = 0; m < 3; ++m) {
    std::map<std::string, std::string> c = csv_cells(header_names(*one.sweep), one.rows[m]);
    if (stable_row(c)) rms[m] = std::stod(c["rms_impedance_error"]);
  }
  return rms;
}

std::string sweep_command(const ContactTuningRequest& r, const ScenarioSweep& sweep, double lo, double hi) {
  std::string command = "impctl sweep " + r.scenario_path + " --grid controller_model.inertia_scale=" + format_number(lo) +
                        ":" + format_number(hi) + ":" + std::to_string(r.validate);
  for (const auto& ov : sweep.spec().sets) command += " --set " + ov.key + "=" + ov.value;
  return command + " --controller all --csv validation.csv";
}

analysis1d::ContactValidation validate_designs(const ContactTuningRequest& r, const analysis1d::ContactTuning& t,
                                               const std::atomic<bool>* stop, std::string* validation_rows,
                                               const SweepWatch& watch, ParamErrors& errors) {
  analysis1d::ContactValidation v;
  v.points = r.validate;
  v.scale_lower = 1.0 + t.settings.box.eps_m.lower;
  v.scale_upper = 1.0 + t.settings.box.eps_m.upper;
  v.contact_tolerance = r.contact_tolerance;
  std::vector<Override> tuned = r.sets;
  for (const auto& [key, value] : t.keys) tuned.push_back({key, value});
  const SweepRun box = sweep_inertia_scale(r, tuned, v.scale_lower, v.scale_upper, r.validate, "validation", stop, watch, errors);
  if (!box.sweep) return v;
  v.complete = box.done >= box.sweep->points();
  v.sweep_command = sweep_command(r, *box.sweep, v.scale_lower, v.scale_upper);
  v.nominal_configured = nominal_rms(r, r.sets, v.complete, stop, watch, errors);
  v.nominal_tuned = nominal_rms(r, tuned, v.complete, stop, watch, errors);
  for (Method m : kAllMethods) {
    v.methods.emplace_back();
    v.methods.back().method = m;
  }
  for (long i = 0; i < box.done * 3; ++i) {
    std::map<std::string, std::string> c = csv_cells(header_names(*box.sweep), box.rows[static_cast<std::size_t>(i)]);
    count_row(c, r.contact_tolerance, v.methods[static_cast<std::size_t>(i % 3)]);
  }
  if (validation_rows) {
    *validation_rows = box.sweep->signature() + box.sweep->header();
    for (long i = 0; i < box.done * 3; ++i) *validation_rows += box.rows[static_cast<std::size_t>(i)];
  }
  return v;
}

}  // namespace

std::optional<NormalRun> run_normal_problem(const std::string& path, const std::vector<Override>& sets, ParamErrors& errors) {
  NormalRun out;
  std::optional<RobotScenario> s;
  if (!load_scenario(path, sets, s, out, errors)) return std::nullopt;
  // every control sample of the nominal DB-IC run; the configurations kept every stride-th, at
  // most kMaxConfigurations
  const SimulationSettings& sim = s->simulation;
  const double expected = std::floor(sim.duration / sim.control_period + 1e-9) + 1.0;
  const long stride = static_cast<long>(std::max(1.0, std::ceil(expected / static_cast<double>(kMaxConfigurations))));
  ApparentMassAlongRun observer(*out.plant, out.problem.normal, stride, out);
  RunOptions options;
  options.keep_samples = false;
  options.observer = &observer;
  run_robot_scenario(*s, Method::kDynamicsBased, options);
  if (out.problem.mass.count == 0) {
    errors.push_back({"--scenario", path, "the arm cannot move along the wall's normal anywhere on its nominal run"});
    return std::nullopt;
  }
  return out;
}

ParamErrors validate(const ContactTuningRequest& r, const std::string& prefix) {
  ParamErrors errors;
  if (r.validate < 0 || r.validate == 1 || r.validate > 1000) {
    errors.push_back({prefix + "validate", std::to_string(r.validate), "must be 0 (none) or an integer in [2, 1000]"});
  }
  if (r.jobs < 0 || r.jobs > 1024) errors.push_back({prefix + "jobs", std::to_string(r.jobs), "must be 0 (all cores) to 1024"});
  if (!(r.contact_tolerance > 0.0 && r.contact_tolerance <= 1.0)) {
    errors.push_back({prefix + "contact-tolerance", format_number(r.contact_tolerance),
                      "must be in (0, 1]: a fraction of the model's contact time"});
  }
  if (!r.eps_m) {
    errors.push_back({prefix + "uncertainty", "(missing)",
                      "required to tune a scenario: eps_M=A:B, the controllers' mass error (controller_model.inertia_scale = 1 + eps_M)"});
  }
  if (r.methods.empty()) errors.push_back({prefix + "method", "(none)", "must name at least one of db, pb, im"});
  return errors;
}

std::optional<analysis1d::ContactTuning> tune_contact_scenario(const ContactTuningRequest& request, ParamErrors& errors,
                                                               const std::atomic<bool>* stop, std::string* validation_rows,
                                                               const SweepWatch& watch, const std::string& prefix) {
  const ParamErrors bad_request = validate(request, prefix);
  errors.insert(errors.end(), bad_request.begin(), bad_request.end());
  if (!errors.empty()) return std::nullopt;
  std::optional<NormalRun> run = run_normal_problem(request.scenario_path, request.sets, errors);
  if (!run) return std::nullopt;
  analysis1d::ContactTuning t;
  t.problem = run->problem;
  t.params = analysis1d::normal_params(t.problem);
  analysis1d::TuneSettings search = request.search;
  search.response = AnalysisConfigSource::builtin().load().config.accuracy;
  t.settings = analysis1d::normal_settings(t.problem, *request.eps_m, search, request.max_radius);
  ParamErrors bad = analysis1d::validate(t.settings);
  for (auto& e : bad) {  // the sampling is the scenario's
    if (e.field.rfind("sampled.period", 0) == 0 || e.field == "--period") e.field = "simulation.control_period";
    if (e.field.rfind("sampled.delay", 0) == 0 || e.field == "--delay") e.field = "simulation.computation_delay";
  }
  errors.insert(errors.end(), bad.begin(), bad.end());
  const ParamErrors bad_p = analysis1d::validate(t.params);
  errors.insert(errors.end(), bad_p.begin(), bad_p.end());
  if (!errors.empty()) return std::nullopt;
  t.designs = analysis1d::tune_methods(t.params, t.settings, request.methods).designs;
  t.keys = analysis1d::design_keys(t.designs);
  if (request.validate > 0) {
    t.validation = validate_designs(request, t, stop, validation_rows, watch, errors);
    if (!errors.empty()) return std::nullopt;
  }
  return t;
}

std::optional<ArmConfigurations> arm_configurations(const ArmTuningRequest& r, ParamErrors& errors,
                                                    const std::string& prefix) {
  const ParamErrors bad = analysis1d::validate(analysis1d::ArmRegion{JointVector(), r.spread, r.samples}, prefix);
  errors.insert(errors.end(), bad.begin(), bad.end());
  if (!errors.empty()) return std::nullopt;
  ArmConfigurations c;
  if (!r.along.empty()) {
    const std::optional<NormalRun> run = run_normal_problem(r.along, {}, errors);
    if (!run) return std::nullopt;
    c = {run->plant, run->problem.arm, "along the nominal DB-IC run of " + r.along,
         analysis1d::evenly_thinned(run->configurations, static_cast<std::size_t>(r.samples))};
    return c;
  }
  robot_files::RobotQuery query;
  query.source.model = r.robot;
  query.source.tip = r.tip;
  query.source.site = r.site;
  query.at = r.at;
  query.task = "x";
  const robot_files::RobotQueryResult arm = robot_files::resolve_robot_query(query, prefix);
  errors.insert(errors.end(), arm.errors.begin(), arm.errors.end());
  if (!errors.empty()) return std::nullopt;
  c.model = arm.model;
  c.name = r.robot;
  c.where = "within +-" + format_number(r.spread) + " of q = [";
  for (int i = 0; i < arm.q.size(); ++i) c.where += (i ? ", " : "") + format_number(arm.q(i));
  c.where += "]";
  c.q = analysis1d::region_configurations(*arm.model, {arm.q, r.spread, r.samples});
  return c;
}

ParamErrors validate(const ArmTuningRequest& r, const std::string& prefix) {
  ParamErrors errors = analysis1d::validate(analysis1d::ArmRegion{JointVector(), r.spread, r.samples}, prefix);
  if (!r.along.empty() && !r.robot.empty()) {
    errors.push_back({prefix + "robot", r.robot, "conflicts with " + prefix + "along, whose arm is the scenario's"});
  }
  if (!r.along.empty() && r.at) {
    std::string at;
    for (double v : *r.at) at += (at.empty() ? "" : ",") + format_number(v);
    errors.push_back({prefix + "at", at, "is " + prefix + "robot's region; " + prefix + "along follows the scenario's run"});
  }
  if (r.along.empty() && r.robot.empty()) errors.push_back({prefix + "robot", "(missing)", "names the arm (or " + prefix + "along a scenario)"});
  if (r.axes.empty()) errors.push_back({prefix + "axis", "(none)", "must name at least one of x, y, z, rx, ry, rz"});
  return errors;
}

std::vector<analysis1d::ArmAxisTuning> arm_tuning_problems(const ArmTuningRequest& r, const analysis1d::Params& problem,
                                                           const analysis1d::TuneSettings& settings,
                                                           ArmConfigurations& arm, ParamErrors& errors,
                                                           const std::string& prefix) {
  const ParamErrors bad_request = validate(r, prefix);
  errors.insert(errors.end(), bad_request.begin(), bad_request.end());
  if (!errors.empty()) return {};
  std::optional<ArmConfigurations> c = arm_configurations(r, errors, prefix);
  if (!c) return {};
  arm = *c;
  std::vector<analysis1d::ArmAxisTuning> problems =
      analysis1d::arm_axis_problems(*arm.model, arm.q, r.axes, problem, settings, arm.where, errors, prefix);
  for (const analysis1d::ArmAxisTuning& a : problems) {
    const ParamErrors bad = analysis1d::validate(a.settings);
    errors.insert(errors.end(), bad.begin(), bad.end());
  }
  return problems;
}

}  // namespace impctl::yaml
