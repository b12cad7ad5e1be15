#pragma once
// Tuning from files: a contact scenario's 1-D loop along the wall's normal from its nominal DB-IC
// run, the designs, and their validation by sweeping the scenario over the box
// (analysis1d/contact_tuning.hpp, scenario_sweep.hpp); and a real arm's axes over a region of a
// robot file's configurations or along a scenario's run (analysis1d/arm_tuning.hpp). impctl
// tune --scenario, --robot and --along, and the Python package's impctl.tune, are these.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "impctl/analysis1d/contact_tuning.hpp"
#include "impctl/robot/robot_model.hpp"
#include "impctl/yaml/overrides.hpp"
#include "impctl/yaml/scenario_sweep.hpp"

namespace impctl::yaml {

/// The configurations a NormalRun keeps at most (--along's --samples at most this): 1e5 of 12
/// joints is 10 MB, whatever the run's duration.
inline constexpr long kMaxConfigurations = 100000;

/// A scenario's loop along its wall's normal, and what its nominal run saw.
struct NormalRun {
  analysis1d::NormalProblem problem;
  std::shared_ptr<const RobotModel> plant;  ///< the true arm, with its tool
  /// the run's configurations where the arm moves along u, every stride-th: at most kMaxConfigurations
  std::vector<JointVector> configurations;
};

/// Loads `path` with `sets` and runs it once (DB-IC, every control sample's apparent mass along
/// the wall's normal taken as it goes, in constant memory but for the configurations kept). The
/// impedance must have the normal as an eigenvector of M, B and K (a 1-D loop along it). nullopt
/// with errors naming the field.
std::optional<NormalRun> run_normal_problem(const std::string& path, const std::vector<Override>& sets, ParamErrors& errors);

struct ContactTuningRequest {
  std::string scenario_path;
  std::vector<Override> sets;          ///< the scenario's overrides, as --set
  std::optional<analysis1d::ErrorRange> eps_m;  ///< the box (required): controller_model.inertia_scale - 1
  /// the search's ranges, grid and criterion (its box and requirement are the problem's);
  /// response: the time-domain criteria's (the built-in 1-D config's by default)
  analysis1d::TuneSettings search;
  std::vector<Method> methods{kAllMethods.begin(), kAllMethods.end()};
  double max_radius = 1.0;             ///< every |z| < this on the box
  int validate = 5;                    ///< inertia_scale values swept (0: no validation), else [2, 1000]
  int jobs = 0;                        ///< the validation's threads (0: every core)
  /// a validation run is in contact where the ideal model is when out of contact for at most
  /// this fraction of the model's contact time while the model is in contact
  double contact_tolerance = 0.01;
};

/// Fields named prefix + the option's name ("--validate", "--uncertainty", ...).
ParamErrors validate(const ContactTuningRequest& request, const std::string& prefix = "--");

/// Told when a sweep of the validation starts: what, its plant steps and its counters; what it
/// returns is kept until that sweep ends (a progress display).
using SweepWatch = std::function<std::shared_ptr<void>(const std::string& what, double plant_steps, const SweepProgress& progress)>;

/// The problem (run_normal_problem), the designs, and when request.validate > 0 the validation;
/// stops taking points once `stop` is true (validation.complete false). `validation_rows`: when
/// not null, the validation's CSV as impctl sweep writes it (signature, header, rows so far).
/// nullopt with errors naming the field (the request's as prefix + its option's name: "--" for
/// the command line, "" for Python's arguments).
std::optional<analysis1d::ContactTuning> tune_contact_scenario(const ContactTuningRequest& request, ParamErrors& errors,
                                                               const std::atomic<bool>* stop = nullptr,
                                                               std::string* validation_rows = nullptr,
                                                               const SweepWatch& watch = {},
                                                               const std::string& prefix = "--");

/// A real arm's configurations to tune over: a region of a robot file's (robot, tip or site, at),
/// or along a scenario's nominal DB-IC run (along), and the task axes.
struct ArmTuningRequest {
  std::string robot, tip, site;         ///< a .urdf, a .xml or paper-two-link, as impctl robot takes it
  std::optional<std::vector<double>> at;  ///< the region's centre; empty: mid-range
  std::string along;                    ///< a scenario file instead of robot
  double spread = 0.3;                  ///< the region's half-width per joint [rad or m]
  int samples = 200;                    ///< the region's configurations, or the run's kept (evenly)
  std::vector<TaskAxis> axes{TaskAxis::kX};
};

/// spread and samples in range, robot or along (not both), at only with robot, an axis; fields
/// prefix + the option's name.
ParamErrors validate(const ArmTuningRequest& request, const std::string& prefix = "--");

/// The arm, its name, its configurations and where they are ("within +-0.3 of q = [...]").
struct ArmConfigurations {
  std::shared_ptr<const RobotModel> model;
  std::string name, where;
  std::vector<JointVector> q;
};

/// The request's configurations (analysis1d::region_configurations, or the run's thinned by
/// evenly_thinned). nullopt with errors naming prefix + the option (at, spread, samples, tip, ...).
std::optional<ArmConfigurations> arm_configurations(const ArmTuningRequest& request, ParamErrors& errors,
                                                    const std::string& prefix = "--");

/// Each axis's 1-D problem over the request's configurations (analysis1d::arm_axis_problems on
/// `problem` and `settings`), its settings validated; `arm` gets the arm's name and where.
std::vector<analysis1d::ArmAxisTuning> arm_tuning_problems(const ArmTuningRequest& request,
                                                           const analysis1d::Params& problem,
                                                           const analysis1d::TuneSettings& settings,
                                                           ArmConfigurations& arm, ParamErrors& errors,
                                                           const std::string& prefix = "--");

}  // namespace impctl::yaml
