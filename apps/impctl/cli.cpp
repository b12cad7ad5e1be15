// impctl's command line: the options of every command and their dispatch (run_cli, cli.hpp).

#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/parameters_doc.hpp"
#include "output.hpp"
#include "output_file.hpp"

namespace impctl::app {

namespace {

// a subcommand's footer: the exit status and the docs that explain what it prints
using Docs = std::function<std::string(const std::string& pages)>;

// impctl analyze
CLI::App* add_analyze_command(CLI::App& app, AnalyzeOptions& analyze, const Docs& docs) {
  CLI::App* a = app.add_subcommand("analyze", "The paper's 1-D accuracy/robustness analysis (Sec. 3, 4.3)");
  a->add_option("--config", analyze.config_path,
                "YAML configuration (layout: configs/paper-1d.yaml); default: the paper's example of Sec. 3.5");
  a->add_option("--set", analyze.sets,
                "Override one config value, KEY=VALUE (repeatable), e.g. --set impedance.damping=400 "
                "--set robustness.range=[-2,2]")
      ->allow_extra_args(false);
  a->add_flag("--json", analyze.json, "Print the analysis as JSON (schema impctl.analyze/1, docs/analysis-1d.md)");
  a->add_option("--sweep", analyze.sweep,
                "Eigenvalues of all three methods over a range of one value, NAME=START:STOP:COUNT; NAME is eps_M, "
                "eps_B, eps_K or a numeric config key (e.g. im.integration_step). Fig. 2: eps_B=-0.8:0.8:161");
  a->add_option("--csv", analyze.csv_path, "Write the --sweep CSV to this file (default: stdout)");
  a->add_flag("--print-config", analyze.print_config, "Print the resolved configuration as YAML and exit");
  a->add_option("--robot", analyze.robot,
                "A real arm as the plant: a URDF (.urdf) or an MJCF (.xml); plant.mass becomes its apparent mass "
                "along --axis at --at, 1 / (u^T J H^-1 J^T u)");
  a->add_option("--tip", analyze.tip, "--robot's URDF end-effector link (e.g. panda_link8)");
  a->add_option("--site", analyze.site, "--robot's MJCF end-effector site");
  a->add_option("--at", analyze.at, "--robot's configuration q1,...,qn [rad or m] (default: mid-range)");
  a->add_option("--axis", analyze.axis, "--robot's task axis: x, y, z, rx, ry or rz (default: x)");
  a->add_flag("--sampled", analyze.sampled,
              "Also the sampled-data loops: the controller every --period with its torque held, --delay samples late "
              "(docs/tuning.md)");
  a->add_option("--period", analyze.period, "--sampled's control period [s] (default 0.01, the paper's)");
  a->add_option("--delay", analyze.delay, "--sampled's computation delay [whole samples] (default 0)");
  a->footer("Config keys (all in configs/paper-1d.yaml): plant.{mass,damping,stiffness} or plant.{zeta,omega,gain}; "
            "impedance.{...} likewise; pb.{p_gain,d_gain}; im.{p_gain,d_gain,integration_step,predictor}; "
            "errors.{eps_M,eps_B,eps_K}; robustness.{range,tolerance,scan_points}; "
            "accuracy.{force_step,x0_step,offset,duration,samples}.\n" +
            docs("docs/analysis-1d.md, docs/tuning.md (--sampled)"));
  return a;
}

// impctl simulate
CLI::App* add_simulate_command(CLI::App& app, SimulateOptions& simulate, const Docs& docs) {
  CLI::App* sim = app.add_subcommand("simulate", "A contact task under DB-IC, PB-IC, IM-IC: the paper's planar task (Sec. 5, "
                                                  "Figs. 4-9) or the wall-and-slide task on any arm (a scenario with task.axes)");
  sim->footer(docs("docs/simulation.md (the metrics, the CSV), docs/robots.md (any arm), docs/plants.md (--plant)"));
  sim->add_option("scenario", simulate.scenario_path, "Scenario YAML (configs/paper-2d-*.yaml, configs/panda-wall*.yaml)");
  sim->add_flag("--list-keys", simulate.list_keys, "List every scenario key with its unit and meaning, and exit");
  sim->add_option("--controller", simulate.controller, "db, pb, im or all (default: all)");
  sim->add_option("--set", simulate.sets, "Override one scenario value, KEY=VALUE (repeatable), e.g. --set wall.stiffness=2e5");
  sim->add_option("--csv", simulate.csv_path,
                  "Write the time series, a row per control sample and method: method,t; q_J, qdot_J for each joint J "
                  "of the arm; A, Adot, A_model, A0, FA for each task axis A; tau_J; ref_A; in_contact; FA_measured; "
                  "holding,fault. The planar task: joints joint1, joint2, axes x, y (docs/simulation.md)");
  sim->add_flag("--json", simulate.json, "Print the metrics as JSON (schema impctl.simulate/2)");
  sim->add_flag("--print-config", simulate.print_config, "Print the resolved scenario as YAML and exit");
  sim->add_option("--plant", simulate.plant,
                  "builtin (RK4, default) or mujoco (MuJoCo 2.2.2's split step, a wall of stated stiffness; "
                  "docs/plants.md)");
  return sim;
}

// impctl sweep
CLI::App* add_sweep_command(CLI::App& app, SweepOptions& sweep, const Docs& docs) {
  CLI::App* sw = app.add_subcommand("sweep", "A contact scenario over a grid of its keys (or a list of variants), every method, on a thread "
                                             "pool, into a CSV that the same command resumes (docs/sweeps.md)");
  sw->footer(docs("docs/sweeps.md"));
  sw->add_option("scenario", sweep.scenario_path, "Scenario YAML (configs/paper-2d-*.yaml, configs/panda-wall*.yaml)");
  sw->add_option("--grid", sweep.grid,
                 "An axis of the grid, KEY=START:STOP:COUNT (repeatable; any numeric scenario key), e.g. "
                 "--grid controller_model.end_mass=2:6:50 --grid wall.stiffness=5e4:2e5:50");
  sw->add_option("--points", sweep.points_path,
                 "Instead of --grid, a YAML list of points, each a mapping of scenario keys to values with an "
                 "optional label (docs/sweeps.md)");
  sw->add_option("--set", sweep.sets, "Override one scenario value for every point, KEY=VALUE (repeatable)");
  sw->add_option("--controller", sweep.controller, "db, pb, im or all (default: all)");
  sw->add_option("--csv", sweep.csv_path, "The rows' file (required); a rerun of the same command resumes it");
  sw->add_option("--jobs", sweep.jobs, "Threads (default: every core)");
  sw->add_option("--plant", sweep.plant, "builtin (default) or mujoco");
  return sw;
}

// impctl tune
CLI::App* add_tune_command(CLI::App& app, TuneOptions& tune, const Docs& docs) {
  CLI::App* tu = app.add_subcommand("tune", "The most accurate design of each method proven stable over a box of model "
                                            "errors, continuous or sampled (docs/tuning.md)");
  tu->footer(docs("docs/tuning.md"));
  tu->add_option("--config", tune.config_path, "YAML configuration as for analyze (default: the paper's example)");
  tu->add_option("--set", tune.sets, "Override one config value, KEY=VALUE (repeatable)");
  tu->add_option("--uncertainty", tune.uncertainty,
                 "An axis of the box, eps_M=A:B, eps_B=A:B or eps_K=A:B (repeatable; an axis not given is held at the "
                 "config's error)");
  tu->add_option("--method", tune.method, "db, pb, im or all (default: all)");
  tu->add_flag("--sampled", tune.sampled, "Stability and accuracy in sampled data (--period, --delay)");
  tu->add_option("--period", tune.period, "--sampled's control period [s] (default 0.01)");
  tu->add_option("--delay", tune.delay, "--sampled's computation delay [whole samples] (default 0)");
  tu->add_option("--accuracy", tune.accuracy,
                 "eigen (distance of the controller pair from the impedance's, default), force_step, x0_step or offset "
                 "(RMS of the response against the ideal model)");
  tu->add_option("--min-damping", tune.min_damping, "Continuous margin: every damping ratio on the box at least this");
  tu->add_option("--max-radius", tune.max_radius, "Sampled margin: every |z| on the box below this (default 1)");
  tu->add_option("--range", tune.ranges,
                 "A search range, P=A:B [1/s^2], D=A:B [1/s] or dt=A:B [s] (defaults 1:1e5, 0.1:1e3, 1e-4:0.05)");
  tu->add_option("--grid", tune.grid, "Grid points per parameter (default 51; Delta t gets half)");
  tu->add_option("--pareto", tune.pareto, "Also the Pareto front over this many boxes, the given one scaled by k/N of --pareto-max");
  tu->add_option("--pareto-max", tune.pareto_max, "The Pareto front's largest box, as a multiple of the given (default 2)");
  tu->add_option("--robot", tune.robot,
                 "A real arm (URDF, MJCF or paper-two-link): per --axis, the plant's mass is the arm's apparent mass "
                 "over the region, and its range there joins eps_M's uncertainty");
  tu->add_option("--tip", tune.tip, "--robot's URDF end-effector link");
  tu->add_option("--site", tune.site, "--robot's MJCF end-effector site");
  tu->add_option("--at", tune.at, "--robot's region centre q1,...,qn [rad or m] (default: mid-range)");
  tu->add_option("--axis", tune.axis, "--robot's task axes, tuned one by one: x, y, z, rx, ry, rz, comma-separated (default x)");
  tu->add_option("--spread", tune.spread, "--robot's region: each joint within +-this of --at, in its range (default 0.3)");
  tu->add_option("--samples", tune.samples, "--robot's (or --along's) configurations, seeded (default 200)");
  tu->add_option("--along", tune.along,
                 "As --robot, over the configurations of this scenario's nominal DB-IC run (its true arm) instead of a "
                 "region: the apparent mass along a task");
  tu->add_option("--scenario", tune.scenario,
                 "A contact scenario (configs/paper-2d-*.yaml, configs/panda-wall*.yaml): its 1-D loop along the wall's "
                 "normal at its control period, eps_M as controller_model.mass_scale - 1; the designs validated by "
                 "sweeping it over the box");
  tu->add_option("--validate", tune.validate, "--scenario's validation: mass_scale values swept (default 5; 0: none)");
  tu->add_option("--validation-csv", tune.validation_csv, "--scenario's validation rows, as impctl sweep writes them");
  tu->add_option("--jobs", tune.jobs, "--scenario's validation threads (default: every core)");
  tu->add_option("--contact-tolerance", tune.contact_tolerance,
                 "--scenario's validation: the fraction of the ideal model's contact time a run may be out of contact "
                 "while the model is in it (default 0.01)");
  tu->add_flag("--json", tune.json, "Print as JSON (schema impctl.tune/1)");
  tu->add_option("--csv", tune.csv_path, "Write the designs (or, with --pareto, the front) as CSV");
  return tu;
}

// impctl paper
CLI::App* add_paper_command(CLI::App& app, PaperOptions& paper, const Docs& docs) {
  CLI::App* p = app.add_subcommand("paper", "The paper's printed 1-D numbers (Eqs. 11-15, 24, Table 1) beside impctl's");
  p->footer(docs("docs/analysis-1d.md, docs/paper-errata.md"));
  p->add_flag("--json", paper.json, "Print as JSON (schema impctl.paper/1)");
  return p;
}

// impctl init
CLI::App* add_init_command(CLI::App& app, InitOptions& init, const Docs& docs) {
  CLI::App* i = app.add_subcommand("init", "A commented scenario for your arm from its robot file: a start pose, the wall in front of "
                                           "it, an impedance from its apparent mass, gains and guard from its limits");
  i->footer(docs("docs/robots.md (\"Your own arm\"), docs/choosing.md"));
  yaml::InitialScenarioOptions& s = init.scenario;
  InitialScenarioRequest& req = s.request;
  i->add_option("model", s.model, "A URDF (.urdf, through KDL) or an MJCF (.xml, through MuJoCo)")->required();
  i->add_option("--tip", s.tip, "URDF: the end-effector link");
  i->add_option("--site", s.site, "MJCF: the end-effector site");
  i->add_option("--mjcf", s.mjcf, "A URDF's arm as an MJCF, for --plant mujoco (default: the .xml of the same name beside it; none: no MuJoCo plant)");
  i->add_option("--mjcf-site", s.mjcf_site, "--mjcf's end-effector site (default: the tip's name)");
  i->add_option("--task", init.task, "x,y,z or x,y,z,rx,ry,rz (the pose held)")->capture_default_str();
  i->add_option("--wall-axis", init.wall_axis, "From the end effector to the wall: x, y, z, -x, -y, -z or nx,ny,nz (default: horizontally outward from the base)");
  i->add_option("--wall-distance", req.wall_distance, "The wall's distance in front of the end effector [m]")->capture_default_str();
  i->add_option("--depth", req.depth, "x_0 beyond the wall [m]")->capture_default_str();
  i->add_option("--slide", req.slide_length, "x_0's slide along the wall [m]")->capture_default_str();
  i->add_option("--frequency", req.natural_frequency, "The desired impedance's natural frequency w [rad/s]")->capture_default_str();
  i->add_option("--damping-ratio", req.damping_ratio, "Its damping ratio zeta")->capture_default_str();
  i->add_option("-o,--output", init.output, "The scenario file (default: <model's name>-wall.yaml; -: stdout)");
  i->add_flag("--force", init.force, "Replace --output if it exists");
  return i;
}

// impctl robot
CLI::App* add_robot_command(CLI::App& app, RobotOptions& robot, const Docs& docs) {
  CLI::App* r = app.add_subcommand("robot", "A robot model (URDF, MJCF) as impctl reads it: joints, limits, masses, "
                                            "and the pose, J, H and task-space inertia at a configuration");
  r->footer(docs("docs/robots.md"));
  r->add_option("model", robot.model, "A URDF (.urdf, through KDL), an MJCF (.xml, through MuJoCo) or paper-two-link")
      ->required();
  r->add_option("--tip", robot.tip, "URDF: the end-effector link (e.g. panda_link8)");
  r->add_option("--site", robot.site, "MJCF: the end-effector site (e.g. panda_link8)");
  r->add_option("--base", robot.base, "URDF: the base link (default: the root link)");
  r->add_option("--at", robot.at, "The configuration q1,...,qn [rad or m] (default: the middle of each joint's range)");
  r->add_option("--task", robot.task, "Task axes for Lambda, from x,y,z,rx,ry,rz (default: x,y,z; x,y for 2 joints)");
  r->add_option("--gravity", robot.gravity, "gx,gy,gz [m/s^2] in the base frame (default: the MJCF's, or 0,0,-9.81)");
  r->add_option("--armature", robot.armature, "URDF: rotor inertia per joint a1,...,an [kg m^2], added to H (a URDF has no field for it)");
  r->add_flag("--json", robot.json, "Print as JSON (schema impctl.robot/1)");
  return r;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"impctl: impedance control of robot manipulators (DB-IC, PB-IC, IM-IC after Valency & Zacksenhouse 2003)"};
  app.set_version_flag("--version", std::string(impctl::kVersion) + " (" + impctl::kGitCommit + ")");
  app.require_subcommand(1);
  const std::string exit_status =
      "Exit status: 0 success, 2 bad input (every problem is printed, one per line), 3 an output could not be "
      "written (nothing partial is left under its name), 1 internal error.\n";
  const Docs docs = [&](const std::string& pages) { return exit_status + "Docs: " + pages + "."; };
  app.footer(docs("README.md (the docs' index), docs/notation.md"));

  AnalyzeOptions analyze;
  SimulateOptions simulate;
  SweepOptions sweep;
  TuneOptions tune;
  PaperOptions paper;
  RobotOptions robot;
  InitOptions init;
  CLI::App* a = add_analyze_command(app, analyze, docs);
  CLI::App* sim = add_simulate_command(app, simulate, docs);
  CLI::App* sw = add_sweep_command(app, sweep, docs);
  CLI::App* tu = add_tune_command(app, tune, docs);
  CLI::App* p = add_paper_command(app, paper, docs);
  CLI::App* r = add_robot_command(app, robot, docs);
  CLI::App* in = add_init_command(app, init, docs);
  CLI::App* params = app.add_subcommand("parameters", "Every configurable value as Markdown: docs/parameters.md");
  params->footer(docs("docs/parameters.md"));

  // an unknown command gets a message that names it (CLI11 would only say one is required)
  if (argc > 1 && argv[1][0] != '-' && std::string(argv[1]) != "analyze" && std::string(argv[1]) != "paper" &&
      std::string(argv[1]) != "simulate" && std::string(argv[1]) != "parameters" && std::string(argv[1]) != "robot" &&
      std::string(argv[1]) != "init" && std::string(argv[1]) != "sweep" && std::string(argv[1]) != "tune") {
    std::cerr << "impctl: error: unknown command '" << argv[1]
              << "': expected analyze, tune, simulate, sweep, paper, robot, init or parameters\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "impctl: error: " << e.what() << "\n";
    std::cerr << "impctl: run 'impctl --help' or 'impctl analyze --help' for the options\n";
    return kExitBadInput;
  }

  // every command's printed output is checked at the end: a full disk or a failed write is an
  // error (kExitWriteFailed), a reader that has gone is a quiet end (output_file.hpp)
  int status = kExitBadInput;
  try {
    if (a->parsed()) status = run_analyze(analyze);
    if (p->parsed()) status = run_paper(paper);
    if (tu->parsed()) {
      tune.period_given = tu->get_option("--period")->count() > 0;
      tune.delay_given = tu->get_option("--delay")->count() > 0;
      status = run_tune(tune);
    }
    if (sim->parsed()) status = run_simulate(simulate);
    if (sw->parsed()) status = run_sweep_command(sweep);
    if (r->parsed()) status = run_robot(robot);
    if (in->parsed()) status = run_init(init);
    if (params->parsed()) {
      std::cout << impctl::yaml::parameters_markdown();
      status = kExitOk;
    }
  } catch (const std::exception& e) {
    std::cerr << "impctl: internal error: " << e.what() << "\n";
    return 1;
  }
  return finish_stdout(status);
}

}  // namespace impctl::app
