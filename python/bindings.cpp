// The Python module impctl._impctl: a thin translation of the C++ library. Documents come back
// as the same JSON the command line prints (impctl::io), time series as numpy arrays. Bad input
// raises _impctl.ConfigError with the lines the command line prints.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "impctl/analysis1d/sweep.hpp"
#include "impctl/json/analysis_json.hpp"
#include "impctl/json/paper_json.hpp"
#include "impctl/json/robot_json.hpp"
#include "impctl/json/scene_json.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/robot_files/robot_query.hpp"
#include "impctl/sim/run_metrics.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/scenario_sweep.hpp"
#include "impctl/yaml/scenario_tuning.hpp"
#include "impctl/yaml/initial_scenario_file.hpp"
#include "common.hpp"

namespace py = pybind11;
using namespace impctl;

namespace {

using python::ConfigError;
using python::fail;
using python::overrides_of;
using python::scenario_source;
using python::warn;

yaml::AnalysisConfigSource analysis_source(const std::string& config) {
  return config.empty() ? yaml::AnalysisConfigSource::builtin() : yaml::AnalysisConfigSource::from_file(config);
}

analysis1d::AnalysisConfig load_analysis(const std::string& config, const std::vector<std::string>& sets) {
  ParamErrors errors;
  const auto overrides = overrides_of(sets, errors);
  const auto loaded = analysis_source(config).load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) fail(errors);
  warn(loaded.warnings);
  return loaded.config;
}

template <int Rows, int Cols>
py::array_t<double> matrix(const Eigen::Matrix<double, Rows, Cols>& m) {
  py::array_t<double> a({Rows, Cols});
  auto v = a.mutable_unchecked<2>();
  for (int i = 0; i < Rows; ++i)
    for (int j = 0; j < Cols; ++j) v(i, j) = m(i, j);
  return a;
}

std::string analyze_json(const std::string& config, const std::vector<std::string>& sets) {
  const auto c = load_analysis(config, sets);
  return io::to_json(analysis1d::analyze(c), c).dump();
}

std::string analyze_sampled_json(const std::string& config, const std::vector<std::string>& sets, double period,
                                 int delay) {
  const auto c = load_analysis(config, sets);
  analysis1d::SampledSettings s;
  s.period = period;
  s.delay = delay;
  if (const ParamErrors bad = analysis1d::validate(s, ""); !bad.empty()) fail(bad);
  std::array<analysis1d::SampledMethodReport, 3> r;
  {
    py::gil_scoped_release release;
    r = analysis1d::analyze_sampled(c.params, c.robustness, s);
  }
  return io::to_json(r, s).dump();
}

// the search's ranges {"P": (a, b), "D": ..., "dt": ...}, the criterion and the grid into `s`
void search_settings(const std::map<std::string, std::pair<double, double>>& ranges, const std::string& accuracy,
                     int grid, analysis1d::TuneSettings& s, ParamErrors& errors) {
  for (const auto& [name, range] : ranges) {
    analysis1d::ParameterRange r{range.first, range.second};
    if (name == "P") {
      s.p_gain = r;
    } else if (name == "D") {
      s.d_gain = r;
    } else if (name == "dt") {
      s.im_step = r;
    } else {
      errors.push_back({"ranges", "'" + name + "'", "must be P, D or dt (IM-IC's Delta t)"});
    }
  }
  s.grid = grid;
  if (auto a = analysis1d::accuracy_criterion_from_key(accuracy)) {
    s.accuracy = *a;
  } else {
    errors.push_back({"accuracy", "'" + accuracy + "'", "must be eigen, force_step, x0_step or offset"});
  }
}

std::vector<Method> methods_of(const std::vector<std::string>& methods, ParamErrors& errors) {
  std::vector<Method> chosen;
  for (const auto& m : methods) {
    if (auto k = method_from_key(m)) {
      chosen.push_back(*k);
    } else {
      errors.push_back({"method", "'" + m + "'", "must be db, pb or im"});
    }
  }
  return chosen;
}

// the Pareto front's factors: each in (0, 16] and below the box's limit (the estimated mass positive)
void check_pareto(const std::vector<double>& pareto, const analysis1d::UncertaintyBox& box, ParamErrors& errors) {
  for (double f : pareto) {
    if (!(f > 0.0 && f <= 16.0)) errors.push_back({"pareto", format_number(f), "each factor must be in (0, 16]"});
    if (!(f < analysis1d::pareto_limit(box))) {
      errors.push_back({"pareto", format_number(f), "scales eps_M's range below -1 (the estimated mass must stay positive)"});
    }
  }
}

// The arm form of the request (robot or along): empty robot and along, the 1-D config's.
struct ArmArgs {
  std::string robot, tip, site;
  std::vector<double> at;  // empty: mid-range
  std::string along;
  std::vector<std::string> axes;
  double spread = 0.3;
  int samples = 200;
};

// box: [m_lo, m_hi, b_lo, b_hi, k_lo, k_hi], NaN: held at the config's error. With a robot or a
// scenario to go along, per axis of the arm (impctl tune --robot, --along).
std::string tune_json(const std::string& config, const std::vector<std::string>& sets, std::vector<double> box,
                      const std::vector<std::string>& methods, bool sampled, double period, int delay,
                      const std::string& accuracy, double min_damping, double max_radius, int grid,
                      const std::vector<double>& pareto, const std::map<std::string, std::pair<double, double>>& ranges,
                      const ArmArgs& arm) {
  const auto c = load_analysis(config, sets);
  const analysis1d::Params& p = c.params;
  ParamErrors errors;
  if (box.size() != 6) errors.push_back({"uncertainty", std::to_string(box.size()) + " numbers", "must be 6"});
  box.resize(6, std::numeric_limits<double>::quiet_NaN());
  const double held[3] = {p.errors.eps_m, p.errors.eps_b, p.errors.eps_k};
  for (std::size_t i = 0; i < 6; ++i) {
    if (std::isnan(box[i])) box[i] = held[i / 2];
  }
  analysis1d::TuneSettings s;
  s.box = {{box[0], box[1]}, {box[2], box[3]}, {box[4], box[5]}};
  s.requirement.sampled = sampled;
  s.requirement.sampling.period = period;
  s.requirement.sampling.delay = delay;
  s.requirement.min_damping = min_damping;
  s.requirement.max_radius = max_radius;
  s.response = c.accuracy;
  search_settings(ranges, accuracy, grid, s, errors);
  const std::vector<Method> chosen = methods_of(methods, errors);
  const ParamErrors bad = analysis1d::validate(s);
  errors.insert(errors.end(), bad.begin(), bad.end());
  if (!errors.empty()) fail(errors);
  check_pareto(pareto, s.box, errors);
  if (!errors.empty()) fail(errors);
  const bool on_arm = !arm.robot.empty() || !arm.along.empty();
  if (!on_arm) {
    analysis1d::TuneResult r;
    {
      py::gil_scoped_release release;
      r = analysis1d::tune_methods(p, s, chosen, pareto);
    }
    return io::tune_json(p, s, r.designs, r.front).dump();
  }
  yaml::ArmTuningRequest request{arm.robot, arm.tip, arm.site, std::nullopt, arm.along, arm.spread, arm.samples, {}};
  if (!arm.at.empty()) request.at = arm.at;
  for (const auto& name : arm.axes) {
    const auto parsed = TaskAxes::parse(name);
    if (!parsed || parsed->size() != 1) {
      errors.push_back({"axis", "'" + name + "'", "each must be one of x, y, z, rx, ry, rz"});
    } else {
      request.axes.push_back(parsed->axis(0));
    }
  }
  if (!errors.empty()) fail(errors);
  yaml::ArmConfigurations configurations;
  std::vector<analysis1d::ArmAxisTuning> axes;
  {
    py::gil_scoped_release release;
    axes = yaml::arm_tuning_problems(request, p, s, configurations, errors, "");
    for (const auto& a : axes) check_pareto(pareto, a.settings.box, errors);
    if (errors.empty()) {
      for (auto& a : axes) {
        analysis1d::TuneResult r = analysis1d::tune_methods(a.params, a.settings, chosen, pareto);
        a.designs = std::move(r.designs);
        a.front = std::move(r.front);
      }
    }
  }
  if (!errors.empty()) fail(errors);
  return io::tune_arm_json(configurations.name, arm.along, axes).dump();
}

// impctl tune --scenario: eps_m [lo, hi] (empty: missing)
std::string tune_scenario_json(const std::string& scenario, const std::vector<std::string>& sets,
                               const std::vector<double>& eps_m, const std::vector<std::string>& methods,
                               const std::string& accuracy, double max_radius, int grid,
                               const std::map<std::string, std::pair<double, double>>& ranges, int validate, int jobs,
                               double contact_tolerance) {
  ParamErrors errors;
  yaml::ContactTuningRequest r;
  r.scenario_path = scenario;
  r.sets = overrides_of(sets, errors);
  if (eps_m.size() == 2) r.eps_m = analysis1d::ErrorRange{eps_m[0], eps_m[1]};
  search_settings(ranges, accuracy, grid, r.search, errors);
  r.methods = methods_of(methods, errors);
  r.max_radius = max_radius;
  r.validate = validate;
  r.jobs = jobs;
  r.contact_tolerance = contact_tolerance;
  std::optional<analysis1d::ContactTuning> t;
  if (errors.empty()) {
    py::gil_scoped_release release;
    t = yaml::tune_contact_scenario(r, errors, nullptr, nullptr, {}, "");
  }
  if (!t) fail(errors);
  return io::tune_scenario_json(*t).dump();
}

py::dict sweep(const std::string& config, const std::vector<std::string>& sets, const std::string& name, double start,
               double stop, int count) {
  ParamErrors errors;
  const auto overrides = overrides_of(sets, errors);
  const std::string text = name + "=" + format_number(start) + ":" + format_number(stop) + ":" + std::to_string(count);
  const auto spec = yaml::parse_sweep(text, errors);
  if (spec && !yaml::sweepable(spec->key)) errors.push_back({"sweep", "'" + name + "'", "must be eps_M, eps_B, eps_K or a numeric config key"});
  const auto source = analysis_source(config);
  const auto base = source.load(overrides);
  errors.insert(errors.end(), base.errors.begin(), base.errors.end());
  if (!errors.empty()) fail(errors);
  warn(base.warnings);
  const auto points = yaml::load_sweep(source, overrides, *spec, errors);
  if (!errors.empty()) fail(errors);

  const auto n = static_cast<py::ssize_t>(points.size());
  py::array_t<double> values(n);
  py::array_t<std::complex<double>> eig({n, py::ssize_t{3}, py::ssize_t{4}});
  py::array_t<double> max_real({n, py::ssize_t{3}});
  auto v = values.mutable_unchecked<1>();
  auto e = eig.mutable_unchecked<3>();
  auto r = max_real.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    v(i) = points[static_cast<std::size_t>(i)].first;
    for (std::size_t k = 0; k < kAllMethods.size(); ++k) {
      const auto a = analysis1d::analyze_eigenvalues(
          analysis1d::compose_closed_loop(points[static_cast<std::size_t>(i)].second.params, kAllMethods[k]));
      const std::complex<double> z[4] = {a.model.first, a.model.second, a.controller.first, a.controller.second};
      for (py::ssize_t j = 0; j < 4; ++j) e(i, static_cast<py::ssize_t>(k), j) = z[j];
      r(i, static_cast<py::ssize_t>(k)) = a.max_real_part;
    }
  }
  py::list methods;
  for (Method m : kAllMethods) methods.append(std::string(method_name(m)));
  py::dict out;
  out["name"] = name;
  out["values"] = values;
  out["methods"] = methods;
  out["eigenvalues"] = eig;
  out["max_real"] = max_real;
  return out;
}

py::tuple closed_loop(const std::string& config, const std::vector<std::string>& sets, const std::string& method) {
  const auto c = load_analysis(config, sets);
  const auto m = method_from_key(method);
  if (!m) fail({{"method", "'" + method + "'", "must be one of db, pb, im"}});
  const auto loop = analysis1d::compose_closed_loop(c.params, *m);
  return py::make_tuple(matrix<4, 4>(loop.a), matrix<4, 3>(loop.b));
}

py::list simulate(const std::string& scenario, bool is_text, const std::vector<std::string>& sets,
                  const std::string& controller) {
  ParamErrors errors;
  const auto overrides = overrides_of(sets, errors);
  std::vector<Method> methods;
  if (controller == "all") {
    methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(controller)) {
    methods.push_back(*m);
  } else {
    errors.push_back({"controller", "'" + controller + "'", "must be one of db, pb, im, all"});
  }
  const yaml::ScenarioLoadResult loaded = scenario_source(scenario, is_text).load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) fail(errors);
  warn(loaded.warnings);
  const int joints = loaded.scenario.joint_count();
  const TaskAxes& axes = loaded.scenario.axes;
  const int task = axes.size();

  py::list runs;
  for (Method m : methods) {
    SimulationResult r;
    {
      py::gil_scoped_release release;
      r = run_robot_scenario(loaded.scenario, m);
    }
    const auto n = static_cast<py::ssize_t>(r.samples.size());
    // (samples, width): width the arm's joints or the task's coordinates, from the run itself
    auto series = [&](auto get, int width) {
      py::array_t<double> a({n, static_cast<py::ssize_t>(width)});
      auto v = a.template mutable_unchecked<2>();
      for (py::ssize_t i = 0; i < n; ++i) {
        const Eigen::VectorXd x = get(r.samples[static_cast<std::size_t>(i)]);
        for (int j = 0; j < width; ++j) v(i, j) = x(j);
      }
      return a;
    };
    py::array_t<double> t(n);
    py::array_t<bool> contact(n), holding(n), injected(n);
    auto tv = t.mutable_unchecked<1>();
    auto cv = contact.mutable_unchecked<1>();
    auto hv = holding.mutable_unchecked<1>();
    auto fv = injected.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto& sample = r.samples[static_cast<std::size_t>(i)];
      tv(i) = sample.t;
      cv(i) = sample.in_contact;
      hv(i) = sample.guard.holding;
      fv(i) = sample.fault_injected;
    }
    using S = SimulationSample;
    py::dict run;
    run["method"] = std::string(method_name(m));
    run["key"] = std::string(method_key(m));
    run["metrics_json"] = io::to_json(r.metrics).dump();
    run["t"] = t;
    run["q"] = series([](const S& s) { return Eigen::VectorXd(s.q); }, joints);
    run["qdot"] = series([](const S& s) { return Eigen::VectorXd(s.qdot); }, joints);
    run["x"] = series([](const S& s) { return Eigen::VectorXd(s.x); }, task);
    run["xdot"] = series([](const S& s) { return Eigen::VectorXd(s.xdot); }, task);
    run["x_model"] = series([](const S& s) { return Eigen::VectorXd(s.x_ideal); }, task);
    run["x0"] = series([](const S& s) { return Eigen::VectorXd(s.x0); }, task);
    run["force"] = series([](const S& s) { return Eigen::VectorXd(s.force); }, task);
    run["force_model"] = series([](const S& s) { return Eigen::VectorXd(s.force_ideal); }, task);
    run["force_measured"] = series([](const S& s) { return Eigen::VectorXd(s.force_measured); }, task);
    run["tau"] = series([](const S& s) { return Eigen::VectorXd(s.tau); }, joints);
    run["reference"] = series([](const S& s) { return Eigen::VectorXd(s.reference); }, task);
    run["in_contact"] = contact;
    run["task_axes"] = axes.to_string();
    py::array_t<double> depth(n);
    auto dv = depth.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) dv(i) = r.samples[static_cast<std::size_t>(i)].x0_depth;
    run["x0_depth"] = depth;
    py::list phases;
    for (const InsidePhase& p : r.phases) {
      py::dict d;
      d["begin"] = p.begin;
      d["end"] = p.end;
      d["hold_begin"] = p.hold_begin;
      d["hold_end"] = p.hold_end;
      phases.append(d);
    }
    run["phases"] = phases;
    run["holding"] = holding;
    run["fault_injected"] = injected;
    runs.append(run);
  }
  return runs;
}

// the resolved scenario, or a ConfigError naming every problem
RobotScenario resolved_scenario(const std::string& scenario, bool is_text, const std::vector<std::string>& sets) {
  ParamErrors errors;
  const auto overrides = overrides_of(sets, errors);
  const auto loaded = scenario_source(scenario, is_text).load(overrides);
  errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
  if (!errors.empty()) fail(errors);
  return loaded.scenario;
}

std::string scenario_yaml(const std::string& scenario, bool is_text, const std::vector<std::string>& sets) {
  return yaml::to_yaml(resolved_scenario(scenario, is_text, sets));
}

std::string scene_json(const std::string& scenario, bool is_text, const std::vector<std::string>& sets) {
  return io::scene_json(resolved_scenario(scenario, is_text, sets)).dump();
}

// impctl robot --json, with the options as keyword arguments (their names in the errors)
std::string robot_json(const std::string& model, const std::string& tip, const std::string& site, const std::string& base,
                       const std::optional<std::vector<double>>& at, const std::string& task,
                       const std::optional<std::vector<double>>& gravity, const std::vector<double>& armature) {
  robot_files::RobotQuery query;
  query.source = {model, tip, site, base, std::nullopt, armature};
  query.at = at;
  query.task = task;
  if (gravity) {
    if (gravity->size() != 3) {
      fail({{"gravity", std::to_string(gravity->size()) + " values", "must be three numbers [gx, gy, gz] [m/s^2]"}});
    }
    query.source.gravity_W = Eigen::Vector3d((*gravity)[0], (*gravity)[1], (*gravity)[2]);
  }
  const robot_files::RobotQueryResult r = robot_files::resolve_robot_query(query, "");
  if (!r.ok()) fail(r.errors);
  return io::robot_json(*r.model, r.backend, r.q, r.axes, r.poses).dump();
}

// impctl init, with the options as keyword arguments: the scenario's text and what was chosen
py::dict init_scenario(const std::string& model, const std::string& tip, const std::string& site, const std::string& mjcf,
                       const std::string& mjcf_site, const std::string& task,
                       const std::optional<std::vector<double>>& wall_axis, double wall_distance, double depth,
                       double slide, double frequency, double damping_ratio) {
  yaml::InitialScenarioOptions o{model, tip, site, mjcf, mjcf_site, {}};
  ParamErrors errors;
  if (const std::optional<TaskAxes> axes = TaskAxes::parse(task)) {
    o.request.axes = *axes;
  } else {
    errors.push_back({"task", task, "must be x,y,z or x,y,z,rx,ry,rz"});
  }
  if (wall_axis) {
    if (wall_axis->size() != 3) {
      errors.push_back({"wall_axis", std::to_string(wall_axis->size()) + " values", "must be a direction [nx, ny, nz]"});
    } else {
      o.request.approach_W = Eigen::Vector3d((*wall_axis)[0], (*wall_axis)[1], (*wall_axis)[2]);
    }
  }
  o.request.wall_distance = wall_distance;
  o.request.depth = depth;
  o.request.slide_length = slide;
  o.request.natural_frequency = frequency;
  o.request.damping_ratio = damping_ratio;
  std::optional<yaml::InitialScenarioFile> f;
  if (errors.empty()) f = yaml::initial_scenario_file(o, errors, "");
  // the command line's option names (wall-distance) as Python's (wall_distance)
  for (ParamError& e : errors) std::replace(e.field.begin(), e.field.end(), '-', '_');
  if (!f) fail(errors);
  const InitialScenario& s = f->scenario;
  py::dict d;
  d["text"] = f->text;
  d["start_rule"] = s.start_rule;
  d["q_start"] = std::vector<double>(s.q_start.data(), s.q_start.data() + s.q_start.size());
  d["sigma_min"] = s.sigma_min;
  d["sigma_max"] = s.sigma_max;
  d["wall_point"] = std::vector<double>{s.wall_point_W.x(), s.wall_point_W.y(), s.wall_point_W.z()};
  d["wall_normal"] = std::vector<double>{s.approach_W.x(), s.approach_W.y(), s.approach_W.z()};
  d["mass_translation"] = s.mass_translation;
  d["mass_rotation"] = s.mass_rotation;
  d["lambda_translation"] = s.lambda_translation;
  d["lambda_rotation"] = s.lambda_rotation;
  d["mjcf"] = f->mjcf;
  d["notes"] = f->notes;
  return d;
}

}  // namespace


// a scenario sweep (impctl sweep's engine): the signature, the header, the points, and the rows of
// points [first, last) computed on `jobs` threads
std::unique_ptr<yaml::ScenarioSweep> scenario_sweep(const std::string& scenario, const std::vector<std::string>& sets,
                                                    const std::vector<std::string>& grid, const std::string& controller,
                                                    const std::string& plant, const std::string& points) {
  ParamErrors errors;
  yaml::ScenarioSweepSpec spec;
  spec.scenario_path = scenario;
  spec.sets = overrides_of(sets, errors);
  for (const auto& g : grid) {
    if (auto a = yaml::parse_sweep(g, errors, "grid")) spec.grid.push_back(*a);
  }
  if (!points.empty()) spec.points = yaml::load_sweep_points(points, errors);
  if (controller == "all") {
    spec.methods.assign(kAllMethods.begin(), kAllMethods.end());
  } else if (auto m = method_from_key(controller)) {
    spec.methods.push_back(*m);
  } else {
    errors.push_back({"controller", "'" + controller + "'", "must be one of db, pb, im, all"});
  }
  spec.plant = plant;
  if (plant == "mujoco") {
    spec.plant_maker = mujoco::make_mujoco_plant_or_throw;
  } else if (plant != "builtin") {
    errors.push_back({"plant", "'" + plant + "'", "must be builtin or mujoco"});
  }
  if (!errors.empty()) fail(errors);
  auto sweep = yaml::ScenarioSweep::make(spec, errors);
  if (!sweep) fail(errors);
  return sweep;
}

py::dict sweep_info(const std::string& scenario, const std::vector<std::string>& sets,
                    const std::vector<std::string>& grid, const std::string& controller, const std::string& plant,
                    const std::string& points) {
  const auto sweep = scenario_sweep(scenario, sets, grid, controller, plant, points);
  py::dict d;
  d["points"] = sweep->points();
  d["runs"] = sweep->runs();
  d["signature"] = sweep->signature();
  d["header"] = sweep->header();
  return d;
}

std::vector<std::string> sweep_rows(const std::string& scenario, const std::vector<std::string>& sets,
                                    const std::vector<std::string>& grid, const std::string& controller,
                                    const std::string& plant, long first, long last, int jobs,
                                    const std::string& points) {
  const auto sweep = scenario_sweep(scenario, sets, grid, controller, plant, points);
  if (first < 0 || last > sweep->points() || first > last) {
    fail({{"points", "[" + std::to_string(first) + ", " + std::to_string(last) + ")",
           "must lie within [0, " + std::to_string(sweep->points()) + ")"}});
  }
  std::vector<std::string> rows;
  {
    py::gil_scoped_release release;  // the runs are C++ only
    yaml::run_sweep(*sweep, first, last, jobs, [&](long, const std::vector<std::string>& r) {
      rows.insert(rows.end(), r.begin(), r.end());
    });
  }
  return rows;
}

PYBIND11_MODULE(_impctl, m) {
  m.doc() = "impctl's C++ core; use the impctl package, not this module";
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.attr("__version__") = kVersion;
  m.attr("git_commit") = kGitCommit;
  m.def("analyze_json", &analyze_json, py::arg("config"), py::arg("sets"));
  m.def("paper_json", [] { return io::paper_json().dump(); });
  m.def("ran_to_the_end", &ran_to_the_end, py::arg("status"),
        "True when a run with this status went to its end (ok, a latched fault, far from the model).");
  m.def("analyze_sampled_json", &analyze_sampled_json, py::arg("config"), py::arg("sets"), py::arg("period"),
        py::arg("delay"));
  py::class_<ArmArgs>(m, "ArmArgs")
      .def(py::init<>())
      .def_readwrite("robot", &ArmArgs::robot)
      .def_readwrite("tip", &ArmArgs::tip)
      .def_readwrite("site", &ArmArgs::site)
      .def_readwrite("at", &ArmArgs::at)
      .def_readwrite("along", &ArmArgs::along)
      .def_readwrite("axes", &ArmArgs::axes)
      .def_readwrite("spread", &ArmArgs::spread)
      .def_readwrite("samples", &ArmArgs::samples);
  m.def("tune_json", &tune_json, py::arg("config"), py::arg("sets"), py::arg("box"), py::arg("methods"),
        py::arg("sampled"), py::arg("period"), py::arg("delay"), py::arg("accuracy"), py::arg("min_damping"),
        py::arg("max_radius"), py::arg("grid"), py::arg("pareto"), py::arg("ranges"), py::arg("arm"));
  m.def("tune_scenario_json", &tune_scenario_json, py::arg("scenario"), py::arg("sets"), py::arg("eps_m"),
        py::arg("methods"), py::arg("accuracy"), py::arg("max_radius"), py::arg("grid"), py::arg("ranges"),
        py::arg("validate"), py::arg("jobs"), py::arg("contact_tolerance"));
  m.def("sweep", &sweep, py::arg("config"), py::arg("sets"), py::arg("name"), py::arg("start"), py::arg("stop"),
        py::arg("count"));
  m.def("sweep_info", &sweep_info, py::arg("scenario"), py::arg("sets"), py::arg("grid"), py::arg("controller"),
        py::arg("plant"), py::arg("points") = std::string());
  m.def("sweep_rows", &sweep_rows, py::arg("scenario"), py::arg("sets"), py::arg("grid"), py::arg("controller"),
        py::arg("plant"), py::arg("first"), py::arg("last"), py::arg("jobs"), py::arg("points") = std::string());
  m.def("closed_loop", &closed_loop, py::arg("config"), py::arg("sets"), py::arg("method"));
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("is_text"), py::arg("sets"), py::arg("controller"));
  m.def("scenario_yaml", &scenario_yaml, py::arg("scenario"), py::arg("is_text"), py::arg("sets"));
  m.def("scene_json", &scene_json, py::arg("scenario"), py::arg("is_text"), py::arg("sets"));
  m.def("robot_json", &robot_json, py::arg("model"), py::arg("tip"), py::arg("site"), py::arg("base"), py::arg("at"),
        py::arg("task"), py::arg("gravity"), py::arg("armature"));
  const InitialScenarioRequest defaults;  // the library's defaults, not a copy of them
  m.def("init_scenario", &init_scenario, py::arg("model"), py::arg("tip"), py::arg("site"), py::arg("mjcf"),
        py::arg("mjcf_site"), py::arg("task"), py::arg("wall_axis"), py::arg("wall_distance") = defaults.wall_distance,
        py::arg("depth") = defaults.depth, py::arg("slide") = defaults.slide_length,
        py::arg("frequency") = defaults.natural_frequency, py::arg("damping_ratio") = defaults.damping_ratio);
  python::bind_blocks(m);
}
