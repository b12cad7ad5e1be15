// impctl tune --scenario FILE: the 1-D problem of a contact scenario along its wall's normal,
// tuned in sampled data at the scenario's own control period, and the designs validated by
// sweeping the scenario over the box (docs/tuning.md, "On a contact scenario").
//
// The 1-D loop along the normal u, from the scenario:
//   plant      M_p = the arm's apparent mass along u, 1 / (u^T J_v H^-1 J_v^T u), over the
//              nominal DB-IC run; B_p = K_p = 0 (the arm's joints have no damping or stiffness)
//   impedance  M_m = u^T M u, B_m = u^T B u, K_m = u^T K u (translation, in W)
//   sampling   T = simulation.control_period, d = simulation.computation_delay, zero-order hold
// The arm's laws use the model's H(q) (Eqs. 3, 5, 20), so its variation along the task is not an
// error for them; what is, is the model's own: controller_model.inertia_scale = 1 + eps_M makes
// Lambda_believed = (1 + eps_M) Lambda on every axis at every pose (scaled_dynamics.hpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include <Eigen/Cholesky>

#include "commands.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/robot_scenario_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/scenario_sweep.hpp"
#include "output.hpp"
#include "output_file.hpp"
#include "run_control.hpp"
#include "tune_scenario.hpp"
#include "tune_text.hpp"

namespace impctl::app {

using namespace impctl::analysis1d;
using namespace impctl::app::tune_text;

namespace {
// per sample: lambda = 1 / (u^T J_v H^-1 J_v^T u) of the true arm at the sample's q (singular
// configurations, where it is not finite, are skipped); min, max and the sum of logs into `t`,
// and every stride-th usable q into t.q
class ApparentMassAlong final : public SampleObserver {
 public:
  ApparentMassAlong(const RobotModel& plant, const Eigen::Vector3d& u, long stride, TuningScenario& t)
      : plant_(plant), u_(u), stride_(stride), t_(t), data_(plant.make_data()),
        zero_(JointVector::Zero(plant.joint_count())) {
    t_.mass_min = std::numeric_limits<double>::infinity();
    t_.mass_max = 0.0;
  }
  void on_sample(const SimulationSample& s) override {
    plant_.compute(s.q, zero_, data_);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints> j_v = data_.J_WE.topRows<3>();
    const JointVector jt_u = j_v.transpose() * u_;
    const double mobility = jt_u.dot(data_.H.ldlt().solve(jt_u));  // u^T J_v H^-1 J_v^T u
    const double lambda = 1.0 / mobility;
    if (!(std::isfinite(lambda) && lambda > 0.0)) return;
    if (used % stride_ == 0) t_.q.push_back(s.q);
    ++used;
    t_.mass_min = std::min(t_.mass_min, lambda);
    t_.mass_max = std::max(t_.mass_max, lambda);
    log_sum += std::log(lambda);
  }
  long used = 0;
  double log_sum = 0.0;

 private:
  const RobotModel& plant_;
  Eigen::Vector3d u_;
  long stride_;
  TuningScenario& t_;
  RobotData data_;
  JointVector zero_;
};
}  // namespace

bool load_tuning_scenario(const std::string& path, const std::vector<yaml::Override>& overrides,
                          TuningScenario& t, ParamErrors& errors) {
  const std::optional<std::string> text = yaml::read_scenario_text(path, errors);
  if (!text) return false;
  t.path = path;
  t.robot = yaml::is_robot_scenario(*text);
  TaskMatrix mass, damping, stiffness;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  if (t.robot) {
    yaml::RobotScenarioLoadResult r = yaml::load_robot_scenario(*text, path, overrides);
    if (!r.ok()) {
      errors.insert(errors.end(), r.errors.begin(), r.errors.end());
      return false;
    }
    t.arm = std::move(r.scenario);
    t.plant = scenario_plant(t.arm);
    t.normal = t.arm.wall.normal;
    t.arm_name = t.arm.robot_file.model;
    mass = t.arm.impedance.mass.topLeftCorner(3, 3);
    damping = t.arm.impedance.damping.topLeftCorner(3, 3);
    stiffness = t.arm.impedance.stiffness.topLeftCorner(3, 3);
    rotation = t.arm.impedance.compliance_rotation;
    t.period = t.arm.simulation.control_period;
    t.delay = t.arm.simulation.computation_delay;
    t.pb_scheme = t.arm.pb_scheme;
    t.im_scheme = t.arm.im_scheme;
  } else {
    yaml::ScenarioLoadResult r = yaml::ScenarioSource::from_string(*text, path).load(overrides);
    if (!r.ok()) {
      errors.insert(errors.end(), r.errors.begin(), r.errors.end());
      return false;
    }
    t.planar = std::move(r.scenario);
    t.plant = planar_arm(t.planar);
    t.normal = t.planar.wall.normal;
    t.arm_name = t.planar.robot_file.model.empty() ? "the planar two-link arm (Eq. 25)" : t.planar.robot_file.model;
    // the planar task's x, y in a 3 x 3 block (z does not move)
    mass = damping = stiffness = TaskMatrix::Identity(3, 3);
    mass.topLeftCorner(2, 2) = t.planar.impedance.mass;
    damping.topLeftCorner(2, 2) = t.planar.impedance.damping;
    stiffness.topLeftCorner(2, 2) = t.planar.impedance.stiffness;
    t.period = t.planar.simulation.control_period;
    t.delay = t.planar.simulation.computation_delay;
    t.pb_scheme = t.planar.pb_scheme;
    t.im_scheme = t.planar.im_scheme;
  }
  // the impedance along u, in W; a 1-D loop along u needs u to be an eigenvector of each matrix
  const Eigen::Vector3d u = t.normal;
  const auto along = [&](const TaskMatrix& m_c, const char* key) {
    const Eigen::Matrix3d m = rotation * m_c * rotation.transpose();
    const double value = u.dot(m * u);
    if ((m * u - value * u).norm() > 1e-9 * std::max(1.0, m.norm())) {
      errors.push_back({key, "a matrix that couples the wall's normal to the other axes",
                        "must have the wall's normal as an eigenvector for tune --scenario (the 1-D loop along it)"});
    }
    return value;
  };
  t.impedance_mass = along(mass, "impedance.mass");
  t.impedance_damping = along(damping, "impedance.damping");
  t.impedance_stiffness = along(stiffness, "impedance.stiffness");
  if (!errors.empty()) return false;

  // the arm's configurations along the task: the nominal DB-IC run, every control sample, its
  // apparent mass along u taken as the run goes (constant memory); the configurations kept for
  // --along every stride-th sample, at most kMaxConfigurations
  const SimulationSettings& sim = t.robot ? t.arm.simulation : t.planar.simulation;
  const double expected = std::floor(sim.duration / sim.control_period + 1e-9) + 1.0;
  const long stride = static_cast<long>(std::max(1.0, std::ceil(expected / static_cast<double>(kMaxConfigurations))));
  ApparentMassAlong observer(*t.plant, u, stride, t);
  RunOptions options;
  options.keep_samples = false;
  options.observer = &observer;
  const SimulationResult run = t.robot ? run_robot_scenario(t.arm, Method::kDynamicsBased, options)
                                       : run_planar(t.planar, Method::kDynamicsBased, options);
  t.nominal = run.metrics;
  if (observer.used == 0) {
    errors.push_back({"--scenario", path, "the arm cannot move along the wall's normal anywhere on its nominal run"});
    return false;
  }
  t.configurations = observer.used;
  t.mass_nominal = std::exp(observer.log_sum / static_cast<double>(observer.used));
  return true;
}

namespace {

// the CSV's cell `name` of `row` (the sweep's columns, none quoted but status and fault)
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

struct MethodVerdict {
  Method method = Method::kDynamicsBased;
  int runs = 0, stable = 0, passed = 0;  // passed: stable and in contact where the ideal model is
  int most_losses = 0, model_losses = 0;  // contact losses, the robot's most and the model's
  double worst_miss = 0.0;                // time out of the model's contact / the model's contact time
  double worst_rms = 0.0, worst_peak_force = 0.0;
  std::string first_failure;  // "inertia_scale 0.7: ..." 
};

}  // namespace

int run_tune_scenario(const TuneOptions& o) {
  ParamErrors errors;
  std::vector<yaml::Override> overrides;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) overrides.push_back(*parsed);
  }
  const auto conflict = [&](bool given, const char* flag, const std::string& value, const std::string& why) {
    if (given) errors.push_back({flag, value, why});
  };
  conflict(!o.config_path.empty(), "--config", o.config_path, "conflicts with --scenario, which gives the 1-D problem");
  conflict(!o.robot.empty(), "--robot", o.robot, "conflicts with --scenario, whose arm is the scenario's");
  conflict(!o.along.empty(), "--along", o.along, "conflicts with --scenario (--along is for the constant-mass view)");
  conflict(o.sampled, "--sampled", "given", "is implied by --scenario: its simulation.control_period");
  conflict(o.period_given, "--period", format_number(o.period), "comes from the scenario's simulation.control_period");
  conflict(o.delay_given, "--delay", std::to_string(o.delay), "comes from the scenario's simulation.computation_delay");
  conflict(o.min_damping > 0.0, "--min-damping", format_number(o.min_damping),
           "is the continuous margin; a scenario is tuned in sampled data (use --max-radius)");
  conflict(o.pareto > 0, "--pareto", std::to_string(o.pareto), "is for the 1-D config's box (without --scenario)");
  if (o.validate < 0 || o.validate == 1 || o.validate > 1000) {
    errors.push_back({"--validate", std::to_string(o.validate), "must be 0 (none) or an integer in [2, 1000]"});
  }
  if (o.jobs < 0 || o.jobs > 1024) errors.push_back({"--jobs", std::to_string(o.jobs), "must be 0 (all cores) to 1024"});
  if (!(o.contact_tolerance > 0.0 && o.contact_tolerance <= 1.0)) {
    errors.push_back({"--contact-tolerance", format_number(o.contact_tolerance), "must be in (0, 1]: a fraction of the model's contact time"});
  }

  TuneSettings s;
  bool have_eps_m = false;
  for (const auto& text : o.uncertainty) {
    std::string name;
    double lo = 0.0, hi = 0.0;
    if (!parse_range(text, "--uncertainty", name, lo, hi, errors)) continue;
    if (name == "eps_M") {
      s.box.eps_m = {lo, hi};
      have_eps_m = true;
    } else if (name == "eps_B" || name == "eps_K") {
      errors.push_back({"--uncertainty", "'" + text + "'",
                        "has no counterpart on the scenario's arm: its joints have no damping or stiffness (B_p = K_p = "
                        "0), so " + name + " would scale zero; only eps_M (controller_model.inertia_scale - 1)"});
    } else {
      errors.push_back({"--uncertainty", "'" + text + "'", "must be eps_M with --scenario"});
    }
  }
  if (!have_eps_m && errors.empty()) {
    errors.push_back({"--uncertainty", "(missing)",
                      "required with --scenario: eps_M=A:B, the controllers' mass error (controller_model.inertia_scale = 1 + eps_M)"});
  }
  std::vector<Method> methods = search_options(o, s, errors);
  s.response = yaml::AnalysisConfigSource::builtin().load().config.accuracy;
  if (!errors.empty()) return report_errors(errors);

  std::cerr << "impctl: tune: the scenario's nominal DB-IC run, for the arm's configurations along the task\n";
  TuningScenario t;
  if (!load_tuning_scenario(o.scenario, overrides, t, errors)) return report_errors(errors);

  // the 1-D problem along the wall's normal
  Params p = paper_example();
  p.plant = {t.mass_nominal, 0.0, 0.0};
  p.impedance = {t.impedance_mass, t.impedance_damping, t.impedance_stiffness};
  p.im_predictor = t.im_scheme;
  p.errors = {};
  s.requirement.sampled = true;
  s.requirement.sampling.period = t.period;
  s.requirement.sampling.delay = t.delay;
  s.requirement.sampling.pb_scheme = t.pb_scheme;
  s.requirement.max_radius = o.max_radius;
  {
    ParamErrors bad = validate(s);
    for (auto& e : bad) {
      if (e.field.rfind("sampled.period", 0) == 0 || e.field == "--period") e.field = "simulation.control_period";
      if (e.field.rfind("sampled.delay", 0) == 0 || e.field == "--delay") e.field = "simulation.computation_delay";
    }
    errors.insert(errors.end(), bad.begin(), bad.end());
    const ParamErrors bad_p = validate(p);
    errors.insert(errors.end(), bad_p.begin(), bad_p.end());
  }
  if (!errors.empty()) return report_errors(errors);

  std::vector<Design> designs;
  for (Method m : methods) designs.push_back(tune(p, m, s));

  // the designs as the scenario's keys: P and D times the identity in joint space (per unit
  // inertia, Eqs. 5 and 20), the same loop on every task axis
  std::vector<yaml::Override> design_sets;
  for (const Design& d : designs) {
    if (!d.found || d.method == Method::kDynamicsBased) continue;
    const std::string section = d.method == Method::kPositionBased ? "pb." : "im.";
    design_sets.push_back({section + "p_gain", format_number(d.gains.p_gain)});
    design_sets.push_back({section + "d_gain", format_number(d.gains.d_gain)});
    if (d.method == Method::kInstantaneousModel) design_sets.push_back({"im.integration_step", format_number(d.im_step)});
  }

  // validation: the scenario swept over the box, eps_M -> controller_model.inertia_scale; and at
  // the nominal (inertia_scale 1) as configured and as tuned, for the comparison
  std::unique_ptr<yaml::ScenarioSweep> sweep;
  std::vector<std::string> rows;
  std::vector<MethodVerdict> verdicts;
  std::vector<double> nominal_configured, nominal_tuned;  // rms per method (NaN: not ok)
  bool interrupted = false;
  long next = 0;
  const int jobs = yaml::sweep_threads(o.jobs, o.validate);
  std::atomic<bool>& stop = stop_requested();
  // the rows of a sweep over mass_scale, in point order, as far as it got (`done` points)
  const auto sweep_rows = [&](const std::vector<yaml::Override>& sets, double lo, double hi, int count,
                              std::unique_ptr<yaml::ScenarioSweep>& out, long& done) {
    yaml::ScenarioSweepSpec spec;
    spec.scenario_path = o.scenario;
    spec.sets = sets;
    yaml::SweepSpec axis;
    axis.name = axis.key = "controller_model.inertia_scale";
    axis.start = lo;
    axis.stop = hi;
    axis.count = count;
    spec.grid.push_back(axis);
    spec.methods.assign(kAllMethods.begin(), kAllMethods.end());
    out = yaml::ScenarioSweep::make(spec, errors);
    std::vector<std::string> r;
    if (!out) return r;
    r.resize(static_cast<std::size_t>(out->runs()));
    yaml::SweepProgress progress;
    ProgressBar bar("validation", out->plant_steps_per_run() * static_cast<double>(out->runs()),
                    [&] { return static_cast<double>(progress.plant_steps_done.load()); });
    done = yaml::run_sweep(
        *out, 0, out->points(), jobs,
        [&](long index, const std::vector<std::string>& point_rows) {
          for (std::size_t m = 0; m < point_rows.size(); ++m) r[static_cast<std::size_t>(index) * 3 + m] = point_rows[m];
        },
        &stop, &progress);
    return r;
  };
  if (o.validate > 0) {
    std::vector<yaml::Override> tuned_sets = overrides;
    tuned_sets.insert(tuned_sets.end(), design_sets.begin(), design_sets.end());
    std::cerr << "impctl: tune: validating by sweep, " << o.validate << " points x 3 methods on " << jobs
              << " threads, and the nominal as configured and as tuned\n";
    rows = sweep_rows(tuned_sets, 1.0 + s.box.eps_m.lower, 1.0 + s.box.eps_m.upper, o.validate, sweep, next);
    if (!sweep) return report_errors(errors);
    if (next < sweep->points()) interrupted = true;
    const std::string header = sweep->header().substr(0, sweep->header().size() - 1);
    const auto nominal_rms = [&](const std::vector<yaml::Override>& sets) {
      std::unique_ptr<yaml::ScenarioSweep> one;
      long done = 0;
      const std::vector<std::string> r = interrupted ? std::vector<std::string>{} : sweep_rows(sets, 1.0, 1.0, 1, one, done);
      std::vector<double> rms;
      for (std::size_t m = 0; m < 3; ++m) {
        if (done < 1) {
          interrupted = interrupted || one != nullptr;
          rms.push_back(std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        std::map<std::string, std::string> c = csv_cells(one->header().substr(0, one->header().size() - 1), r[m]);
        rms.push_back(ran_to_the_end(c["status"]) && c["diverged"] == "0" ? std::stod(c["rms_impedance_error"])
                                                                          : std::numeric_limits<double>::quiet_NaN());
      }
      return rms;
    };
    nominal_configured = nominal_rms(overrides);
    nominal_tuned = nominal_rms(tuned_sets);
    if (!errors.empty()) return report_errors(errors);
    for (Method m : kAllMethods) {
      MethodVerdict v;
      v.method = m;
      verdicts.push_back(v);
    }
    for (long i = 0; i < next * 3; ++i) {
      std::map<std::string, std::string> c = csv_cells(header, rows[static_cast<std::size_t>(i)]);
      MethodVerdict& v = verdicts[static_cast<std::size_t>(i % 3)];
      ++v.runs;
      const bool stable = ran_to_the_end(c["status"]) && c["diverged"] == "0";  // a far or faulted run still stayed
      const double model_time = stable ? std::stod(c["model_contact_time"]) : 0.0;
      const double miss = stable ? std::stod(c["time_out_of_model_contact"]) / std::max(model_time, 1e-300) : 1.0;
      const bool contact = stable && model_time > 0.0 && miss <= o.contact_tolerance;
      v.stable += stable ? 1 : 0;
      v.passed += contact ? 1 : 0;
      if (!contact && v.first_failure.empty()) {
        v.first_failure = "inertia_scale " + short_number(std::stod(c["controller_model.inertia_scale"])) + ": " +
                          (!stable ? "status " + c["status"]
                                   : model_time > 0.0 ? "out of the model's contact " + fixed(100.0 * miss, 1) + " % of its time"
                                                      : "the ideal model never touches the wall");
      }
      if (stable) {
        v.worst_miss = std::max(v.worst_miss, miss);
        v.most_losses = std::max(v.most_losses, std::stoi(c["contact_losses"]));
        v.model_losses = std::max(v.model_losses, std::stoi(c["model_contact_losses"]));
        v.worst_rms = std::max(v.worst_rms, std::stod(c["rms_impedance_error"]));
        v.worst_peak_force = std::max(v.worst_peak_force, std::stod(c["peak_force"]));
      }
    }
    if (!o.validation_csv.empty()) {
      std::string text = sweep->signature() + sweep->header();
      for (long i = 0; i < next * 3; ++i) text += rows[static_cast<std::size_t>(i)];
      if (const std::string why = write_whole_file(o.validation_csv, text); !why.empty()) {
        return report_write_failure("--validation-csv", o.validation_csv, why);
      }
    }
  }

  std::string sweep_command;
  if (sweep) {
    sweep_command = "impctl sweep " + o.scenario + " --grid controller_model.inertia_scale=" +
                    format_number(1.0 + s.box.eps_m.lower) + ":" + format_number(1.0 + s.box.eps_m.upper) + ":" +
                    std::to_string(o.validate);
    for (const auto& ov : sweep->spec().sets) sweep_command += " --set " + ov.key + "=" + ov.value;
    sweep_command += " --controller all --csv validation.csv";
  }

  if (o.json) {
    nlohmann::json j;
    j["schema"] = "impctl.tune/1";
    j["version"] = version_json();
    j["scenario"] = {{"file", o.scenario},
                     {"arm", t.arm_name},
                     {"normal", {t.normal(0), t.normal(1), t.normal(2)}},
                     {"mass_min", t.mass_min},
                     {"mass_max", t.mass_max},
                     {"mass_nominal", t.mass_nominal},
                     {"configurations", t.configurations}};
    j["problem"] = {{"plant", {{"mass", p.plant.mass}, {"damping", p.plant.damping}, {"stiffness", p.plant.stiffness}}},
                    {"impedance",
                     {{"mass", p.impedance.mass}, {"damping", p.impedance.damping}, {"stiffness", p.impedance.stiffness}}},
                    {"im_predictor", std::string(scheme_key(p.im_predictor))},
                    {"pb_scheme", std::string(scheme_key(t.pb_scheme))}};
    j["tune"] = tune_json(p, s, designs, {});
    nlohmann::json sets = nlohmann::json::object();
    for (const auto& ov : design_sets) sets[ov.key] = std::stod(ov.value);
    j["scenario_keys"] = sets;
    if (sweep) {
      nlohmann::json v;
      v["command"] = sweep_command;
      v["complete"] = !interrupted;
      v["contact_tolerance"] = o.contact_tolerance;
      for (std::size_t m = 0; m < nominal_tuned.size(); ++m) {
        const auto value = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
        v["nominal"].push_back({{"method", std::string(method_name(kAllMethods[m]))},
                                {"rms_impedance_error_configured", value(nominal_configured[m])},
                                {"rms_impedance_error_tuned", value(nominal_tuned[m])}});
      }
      for (const MethodVerdict& m : verdicts) {
        v["methods"].push_back({{"method", std::string(method_name(m.method))},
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
      j["validation"] = v;
    }
    std::cout << j.dump(2) << "\n";
    return interrupted ? interrupted_status() : kExitOk;
  }

  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): robust tuning of a contact scenario (docs/tuning.md)\n";
  os << "scenario: " << o.scenario << "   arm: " << t.arm_name << "\n";
  os << "the 1-D loop along the wall's normal [" << format_number(t.normal(0)) << ", " << format_number(t.normal(1))
     << ", " << format_number(t.normal(2)) << "]:\n";
  os << "  impedance  M_m = " << sci(t.impedance_mass) << " kg, B_m = " << sci(t.impedance_damping)
     << " N s/m, K_m = " << sci(t.impedance_stiffness) << " N/m\n";
  os << "  plant      the arm's apparent mass along it over the nominal DB-IC run's " << t.configurations << " samples: "
     << sci(t.mass_min) << " to " << sci(t.mass_max) << " kg (M_p = " << sci(t.mass_nominal)
     << ", their geometric mean); B_p = K_p = 0\n";
  os << "             the laws use the model's H(q), so this range is not an error for them; the model's own error is:\n";
  os << "  eps_M      controller_model.inertia_scale - 1 (the H and Coriolis terms the controllers believe, scaled; gravity as believed)\n";
  os << "stability: sampled data, T = " << format_number(t.period) << " s (simulation.control_period), delay " << t.delay
     << " (simulation.computation_delay), zero-order hold, every |z| < " << format_number(s.requirement.max_radius)
     << " on the whole box\n";
  const std::string unit = s.accuracy == AccuracyCriterion::kEigen ? "[1/s]" : "[m]";
  os << "accuracy: " << accuracy_criterion_key(s.accuracy) << " " << unit << " at eps_M = 0 (smaller is better)\n\n";
  os << "box: eps_M " << range_text(s.box.eps_m) << "\n\n";
  os << design_table(designs);
  os << "\nthe designs as the scenario's keys (joint space, P I and D I per unit inertia):";
  for (const auto& ov : design_sets) os << " --set " << ov.key << "=" << ov.value;
  os << "\n";
  if (sweep) {
    os << "\nvalidation: the scenario at " << o.validate << " values of controller_model.inertia_scale from "
       << format_number(1.0 + s.box.eps_m.lower) << " to " << format_number(1.0 + s.box.eps_m.upper)
       << ", every method (DB-IC as configured)" << (interrupted ? "; INTERRUPTED, the points so far" : "") << "\n";
    os << "  the same rows: " << sweep_command << "\n";
    os << "  stable: not diverged;  in contact: stable, and out of contact while the ideal model is in contact for at most "
       << format_number(100.0 * o.contact_tolerance) << " % of the model's contact time (--contact-tolerance)\n\n";
    os << pad("method", 8) << pad("runs", 6) << pad("stable", 8) << pad("in contact", 12) << pad("worst out [%]", 15)
       << pad("losses (model)", 16) << pad("worst rms [mm]", 16) << pad("worst peak F [N]", 18) << "first failure\n";
    for (const MethodVerdict& v : verdicts) {
      os << pad(std::string(method_name(v.method)), 8) << pad(std::to_string(v.runs), 6) << pad(std::to_string(v.stable), 8)
         << pad(std::to_string(v.passed), 12) << pad(v.stable > 0 ? fixed(100.0 * v.worst_miss, 2) : "-", 15)
         << pad(v.stable > 0 ? std::to_string(v.most_losses) + " (" + std::to_string(v.model_losses) + ")" : "-", 16)
         << pad(v.stable > 0 ? fixed(1e3 * v.worst_rms, 3) : "-", 16)
         << pad(v.stable > 0 ? fixed(v.worst_peak_force, 1) : "-", 18) << (v.first_failure.empty() ? "-" : v.first_failure)
         << "\n";
    }
    os << "\nat the nominal (inertia_scale 1), rms err [mm]: the scenario's own gains -> the tuned design\n";
    for (std::size_t m = 0; m < nominal_tuned.size(); ++m) {
      const auto mm = [](double x) { return std::isfinite(x) ? fixed(1e3 * x, 3) : std::string("not ok"); };
      os << pad(std::string(method_name(kAllMethods[m])), 8)
         << (kAllMethods[m] == Method::kDynamicsBased ? mm(nominal_tuned[m]) + " (nothing to tune)"
                                                       : mm(nominal_configured[m]) + " -> " + mm(nominal_tuned[m]))
         << "\n";
    }
  }
  std::cout << os.str();
  return interrupted ? interrupted_status() : kExitOk;
}

}  // namespace impctl::app
