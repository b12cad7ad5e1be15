#pragma once
// A sweep of a contact scenario over a grid of its keys: every point of the grid is the scenario
// file with the grid's values set (as --set would), run for each method; one CSV row per point
// and method with the swept values and every metric (run_metrics.hpp). impctl sweep and the
// Python package's sweep_scenarios (on a Dask cluster) are this.
//
// Points are numbered row-major: the last --grid axis varies fastest. With --points instead of a
// grid (sweep_points.hpp), they are the file's points in its order. A point's rows depend on
// its index alone (each run is deterministic and owns its data), so the rows are the same, byte
// for byte, whatever the threads or machines computed them, and a sweep resumed at a point gives
// the rows the uninterrupted one would.
//
// Threads: a ScenarioSweep is constant once made; point_rows() may be called from any number
// of threads at once (each call loads its own scenario, plant and controllers).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "impctl/method.hpp"
#include "impctl/param_error.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/overrides.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/sweep_points.hpp"

namespace impctl::yaml {

/// Makes the plant of a point for an engine other than the built-in one (the MuJoCo adapter's):
/// an error is thrown as std::invalid_argument.
using PlantMaker = std::function<std::unique_ptr<Plant>(const RobotScenario& scenario)>;

struct ScenarioSweepSpec {
  std::string scenario_path;
  std::vector<Override> sets;    ///< fixed overrides, before the grid's
  std::vector<SweepSpec> grid;   ///< 1 or more axes, or none with points
  std::optional<SweepPoints> points;  ///< --points: a list of variants instead of a grid
  std::vector<Method> methods;   ///< 1 or more
  std::string plant = "builtin"; ///< the engine's name, for the record
  PlantMaker plant_maker;        ///< null: the built-in plant
  double max_runs = 1e6;         ///< a bound on points x methods
};

class ScenarioSweep {
 public:
  /// Reads the scenario and checks the grid: each axis' values load (the other axes at their
  /// first value), the total within max_runs. Errors name the option (--grid, --set, scenario).
  static std::unique_ptr<ScenarioSweep> make(const ScenarioSweepSpec& spec, ParamErrors& errors);

  long points() const noexcept { return points_; }
  long runs() const noexcept { return points_ * static_cast<long>(spec_.methods.size()); }
  /// the plant steps of one run, the first point's (for progress and estimates)
  double plant_steps_per_run() const noexcept { return steps_per_run_; }
  const ScenarioSweepSpec& spec() const noexcept { return spec_; }

  /// the values of each axis at point `index` (a grid sweep; empty with points)
  std::vector<double> values(long index) const;
  /// the CSV fields that say which point `index` is, each after a comma: the grid's values, or the
  /// point's label and its value of every key of the points file ("" where it keeps the scenario's)
  std::string point_fields(long index) const;
  /// the start of each of point `index`'s rows for method `m`: "index,method" and its
  /// point_fields, then ","; a resumed file's rows must start so
  std::string row_prefix(long index, Method m) const;
  /// "# impctl sweep: ..." : the arguments that give these rows (a resumed file must show the same)
  std::string signature() const;
  std::string header() const;  ///< the CSV's column names, with "\n"
  /// the CSV lines of point `index`, one per method, each with "\n"; empty if `stop` became true
  /// during the point's runs. A point whose scenario does not load (a combination of values the
  /// scenario refuses) gives rows with status "invalid: ..." and no metrics.
  std::vector<std::string> point_rows(long index, const std::atomic<bool>* stop = nullptr,
                                      std::atomic<std::int64_t>* plant_steps_done = nullptr) const;

 private:
  ScenarioSweep() = default;
  std::vector<Override> overrides(long index) const;
  ScenarioSweepSpec spec_;
  ScenarioSource source_;
  long points_ = 0;
  double steps_per_run_ = 0.0;
};

struct SweepProgress {
  std::atomic<long> points_done{0};
  std::atomic<std::int64_t> plant_steps_done{0};
};

/// The threads that run_sweep starts for `points` points when asked for `jobs` (0: every core):
/// never more than the points, at least one.
int sweep_threads(int jobs, long points);

/// Computes points [first, last) on sweep_threads(jobs, last - first) threads (a pool of std::thread, each taking the next
/// point), handing each point's rows to `sink` in index order as soon as they and all before them
/// are done (sink runs under a lock, one call at a time). Stops taking points once `stop` is true;
/// returns the index of the first point not handed to sink.
long run_sweep(const ScenarioSweep& sweep, long first, long last, int jobs,
               const std::function<void(long index, const std::vector<std::string>& rows)>& sink,
               const std::atomic<bool>* stop = nullptr, SweepProgress* progress = nullptr);

}  // namespace impctl::yaml
