#pragma once
// The subcommands of the impctl app. Each returns the process exit status.

#include <string>
#include <vector>

#include "impctl/yaml/initial_scenario_file.hpp"

namespace impctl::app {

struct AnalyzeOptions {
  std::string config_path;          ///< empty: the built-in paper example
  std::vector<std::string> sets;    ///< KEY=VALUE overrides, in order
  bool json = false;                ///< JSON on stdout instead of the table
  bool print_config = false;        ///< print the resolved config as YAML and stop
  std::string sweep;                ///< NAME=START:STOP:COUNT
  std::string csv_path;             ///< where the sweep goes ("" : stdout)
  /// a real arm as the plant: its apparent mass along `axis` at `at` is plant.mass
  std::string robot;                ///< a .urdf or .xml ("" : the config's plant)
  std::string tip, site;            ///< the end effector (URDF link, MJCF site)
  std::string at;                   ///< "q1,...,qn" ("" : mid-range)
  std::string axis = "x";           ///< one of x, y, z, rx, ry, rz
  /// the sampled-data analysis beside the continuous one (sampled_loop.hpp)
  bool sampled = false;
  double period = 0.01;             ///< control period [s]
  int delay = 0;                    ///< computation delay [whole samples]
};

int run_analyze(const AnalyzeOptions& options);

struct PaperOptions {
  bool json = false;
};

int run_paper(const PaperOptions& options);

}  // namespace impctl::app

namespace impctl::app {

struct SimulateOptions {
  std::string scenario_path;
  std::string controller = "all";  ///< db, pb, im or all
  std::vector<std::string> sets;
  std::string csv_path;
  bool json = false;
  bool print_config = false;
  bool list_keys = false;
  std::string plant = "builtin";   ///< builtin or mujoco
};

int run_simulate(const SimulateOptions& options);

}  // namespace impctl::app

namespace impctl::app {

struct RobotOptions {
  std::string model;    ///< a .urdf, a .xml or paper-two-link
  std::string tip;      ///< URDF tip link
  std::string site;     ///< MJCF site
  std::string base;     ///< URDF base link ("" : the root)
  std::string at;       ///< "q1,...,qn" ("" : mid-range)
  std::string task;     ///< "x,y,z" ("" : x,y,z, or x,y for fewer than 3 joints)
  std::string gravity;  ///< "gx,gy,gz" ("" : the model's default)
  std::string armature; ///< URDF: "a1,...,an" [kg m^2 or kg] ("" : none)
  bool json = false;
};

int run_robot(const RobotOptions& options);

}  // namespace impctl::app

namespace impctl::app {

struct SweepOptions {
  std::string scenario_path;
  std::vector<std::string> grid;   ///< KEY=START:STOP:COUNT, each an axis
  std::string points_path;         ///< --points: a YAML list of variants instead of a grid
  std::vector<std::string> sets;
  std::string controller = "all";
  std::string csv_path;
  int jobs = 0;                    ///< 0: every core
  std::string plant = "builtin";
};

int run_sweep_command(const SweepOptions& options);

}  // namespace impctl::app

namespace impctl::app {

struct TuneOptions {
  std::string config_path;               ///< empty: the built-in paper example
  std::vector<std::string> sets;         ///< KEY=VALUE overrides of the config
  std::vector<std::string> uncertainty;  ///< eps_X=A:B, each an axis of the box
  std::string method = "all";            ///< db, pb, im or all
  bool sampled = false;
  double period = 0.01;
  int delay = 0;
  std::string accuracy = "eigen";        ///< eigen, force_step, x0_step, offset
  double min_damping = 0.0;
  double max_radius = 1.0;
  std::vector<std::string> ranges;       ///< P=A:B, D=A:B, dt=A:B
  int grid = 51;
  int pareto = 0;                        ///< boxes on the Pareto front (0: none)
  double pareto_max = 2.0;               ///< the largest box, as a multiple of the given one
  bool json = false;
  std::string csv_path;                  ///< the designs (or the Pareto front) as CSV
  /// a real arm: its apparent mass along each axis over a region around `at` is the plant's
  /// mass, and that mass's range there the uncertainty on it (eps_M)
  std::string robot;                     ///< a .urdf, a .xml or paper-two-link ("" : the config's plant)
  std::string tip, site;
  std::string at;                        ///< "q1,...,qn" ("" : mid-range)
  std::string axis = "x";                ///< one or more of x, y, z, rx, ry, rz, comma-separated
  double spread = 0.3;                   ///< the region: each joint within +-spread of `at` [rad or m], in its range
  int samples = 200;                     ///< configurations drawn in the region (seeded)
  /// the constant-mass view along a task instead of a region: the configurations of this
  /// scenario's nominal DB-IC run (its true arm), thinned to `samples`
  std::string along;
  /// a contact scenario's own 1-D problem along its wall's normal, tuned at its control period
  /// (tune_scenario.hpp), and validated by sweeping it over the box
  std::string scenario;
  int validate = 5;                      ///< --scenario: mass_scale values swept (0: no validation)
  std::string validation_csv;            ///< --scenario: the validation's rows, as impctl sweep writes them
  int jobs = 0;                          ///< the validation's threads (0: every core)
  /// --scenario's validation: a run is in contact where the ideal model is when it is out of
  /// contact for at most this fraction of the model's contact time while the model is in contact
  double contact_tolerance = 0.01;
  bool period_given = false, delay_given = false;
};

int run_tune(const TuneOptions& options);

}  // namespace impctl::app

namespace impctl::app {

struct InitOptions {
  /// the model, its end effector, its MJCF twin and the request's numbers (their defaults are the
  /// library's, initial_scenario.hpp); the request's axes and approach come from the two texts below
  yaml::InitialScenarioOptions scenario;
  std::string task = "x,y,z,rx,ry,rz";
  std::string wall_axis;         ///< x, -x, ..., or nx,ny,nz ("" : outward from the base)
  std::string output;            ///< "" : <model's name>-wall.yaml; "-": stdout
  bool force = false;
};

int run_init(const InitOptions& options);

}  // namespace impctl::app
