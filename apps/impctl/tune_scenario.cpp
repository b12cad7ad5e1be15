// impctl tune --scenario FILE: a contact scenario's 1-D loop along its wall's normal, tuned in
// sampled data at its own control period and validated by sweeping it over the box; the work is
// the library's (analysis1d/contact_tuning.hpp, yaml/scenario_tuning.hpp), this file checks the
// options and prints.

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "impctl/json/tune_json.hpp"
#include "impctl/version.hpp"
#include "impctl/yaml/scenario_tuning.hpp"
#include "output.hpp"
#include "output_file.hpp"
#include "run_control.hpp"
#include "tune_scenario.hpp"
#include "tune_text.hpp"

namespace impctl::app {

using namespace impctl::analysis1d;
using namespace impctl::app::tune_text;

namespace {

// the options as the library's request; the ones that have no meaning with --scenario refused
yaml::ContactTuningRequest scenario_request(const TuneOptions& o, ParamErrors& errors) {
  yaml::ContactTuningRequest r;
  r.scenario_path = o.scenario;
  for (const auto& text : o.sets) {
    if (auto parsed = yaml::parse_override(text, "--set", errors)) r.sets.push_back(*parsed);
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
  UncertaintyBox box;
  if (parse_uncertainty(o.uncertainty, true, box, errors)) r.eps_m = box.eps_m;
  r.methods = search_options(o, r.search, errors);
  r.max_radius = o.max_radius;
  r.validate = o.validate;
  r.jobs = o.jobs;
  r.contact_tolerance = o.contact_tolerance;
  const ParamErrors bad = yaml::validate(r);
  errors.insert(errors.end(), bad.begin(), bad.end());
  return r;
}

// the library's sweeps shown: a line when the validation starts, and a progress bar on each
std::shared_ptr<void> watch_sweep(const TuneOptions& o, const std::string& what, double plant_steps,
                                  const yaml::SweepProgress& progress) {
  if (what == "validation") {
    std::cerr << "impctl: tune: validating by sweep, " << o.validate << " points x 3 methods on "
              << yaml::sweep_threads(o.jobs, o.validate) << " threads, and the nominal as configured and as tuned\n";
  }
  return std::make_shared<ProgressBar>(what, plant_steps, [&progress] { return static_cast<double>(progress.plant_steps_done.load()); });
}

std::string problem_text(const ContactTuning& tuning) {
  const NormalProblem& t = tuning.problem;
  std::ostringstream os;
  os << "impctl " << kVersion << " (" << kGitCommit << "): robust tuning of a contact scenario (docs/tuning.md)\n";
  os << "scenario: " << t.scenario << "   arm: " << t.arm << "\n";
  os << "the 1-D loop along the wall's normal [" << format_number(t.normal(0)) << ", " << format_number(t.normal(1))
     << ", " << format_number(t.normal(2)) << "]:\n";
  os << "  impedance  M_m = " << sci(t.impedance_mass) << " kg, B_m = " << sci(t.impedance_damping)
     << " N s/m, K_m = " << sci(t.impedance_stiffness) << " N/m\n";
  os << "  plant      the arm's apparent mass along it over the nominal DB-IC run's " << t.mass.count << " samples: "
     << sci(t.mass.min) << " to " << sci(t.mass.max) << " kg (M_p = " << sci(t.mass.geometric_mean())
     << ", the geometric mean of every sample's); B_p = K_p = 0\n";
  os << "             the laws use the model's H(q), so this range is not an error for them; the model's own error is:\n";
  os << "  eps_M      controller_model.inertia_scale - 1 (the H and Coriolis terms the controllers believe, scaled; gravity as believed)\n";
  const TuneSettings& s = tuning.settings;
  os << "stability: sampled data, T = " << format_number(t.period) << " s (simulation.control_period), delay " << t.delay
     << " (simulation.computation_delay), zero-order hold, every |z| < " << format_number(s.requirement.max_radius)
     << " on the whole box\n";
  const std::string unit = s.accuracy == AccuracyCriterion::kEigen ? "[1/s]" : "[m]";
  os << "accuracy: " << accuracy_criterion_key(s.accuracy) << " " << unit << " at eps_M = 0 (smaller is better)\n\n";
  os << "box: eps_M " << range_text(s.box.eps_m) << "\n\n";
  os << design_table(tuning.designs);
  os << "\nthe designs as the scenario's keys (joint space, P I and D I per unit inertia):";
  for (const auto& [key, value] : tuning.keys) os << " --set " << key << "=" << value;
  os << "\n";
  return os.str();
}

std::string validation_text(const ContactValidation& v) {
  std::ostringstream os;
  os << "\nvalidation: the scenario at " << v.points << " values of controller_model.inertia_scale from "
     << format_number(v.scale_lower) << " to " << format_number(v.scale_upper)
     << ", every method (DB-IC as configured)" << (v.complete ? "" : "; INTERRUPTED, the points so far") << "\n";
  os << "  the same rows: " << v.sweep_command << "\n";
  os << "  stable: not diverged;  in contact: stable, and out of contact while the ideal model is in contact for at most "
     << format_number(100.0 * v.contact_tolerance) << " % of the model's contact time (--contact-tolerance)\n\n";
  os << pad("method", 8) << pad("runs", 6) << pad("stable", 8) << pad("in contact", 12) << pad("worst out [%]", 15)
     << pad("losses (model)", 16) << pad("worst rms [mm]", 16) << pad("worst peak F [N]", 18) << "first failure\n";
  for (const ValidationVerdict& m : v.methods) {
    const bool any = m.stable > 0;
    os << pad(std::string(method_name(m.method)), 8) << pad(std::to_string(m.runs), 6) << pad(std::to_string(m.stable), 8)
       << pad(std::to_string(m.passed), 12) << pad(any ? fixed(100.0 * m.worst_miss, 2) : "-", 15)
       << pad(any ? std::to_string(m.most_losses) + " (" + std::to_string(m.model_losses) + ")" : "-", 16)
       << pad(any ? fixed(1e3 * m.worst_rms, 3) : "-", 16) << pad(any ? fixed(m.worst_peak_force, 1) : "-", 18)
       << (m.first_failure.empty() ? "-" : m.first_failure) << "\n";
  }
  os << "\nat the nominal (inertia_scale 1), rms err [mm]: the scenario's own gains -> the tuned design\n";
  const auto mm = [](double x) { return std::isfinite(x) ? fixed(1e3 * x, 3) : std::string("not ok"); };
  for (std::size_t m = 0; m < v.nominal_tuned.size(); ++m) {
    os << pad(std::string(method_name(kAllMethods[m])), 8)
       << (kAllMethods[m] == Method::kDynamicsBased ? mm(v.nominal_tuned[m]) + " (nothing to tune)"
                                                     : mm(v.nominal_configured[m]) + " -> " + mm(v.nominal_tuned[m]))
       << "\n";
  }
  return os.str();
}

}  // namespace

int run_tune_scenario(const TuneOptions& o) {
  ParamErrors errors;
  const yaml::ContactTuningRequest request = scenario_request(o, errors);
  if (!errors.empty()) return report_errors(errors);
  std::cerr << "impctl: tune: the scenario's nominal DB-IC run, for the arm's configurations along the task\n";
  std::string rows;
  const auto watch = [&o](const std::string& what, double steps, const yaml::SweepProgress& progress) {
    return watch_sweep(o, what, steps, progress);
  };
  const std::optional<ContactTuning> tuning =
      yaml::tune_contact_scenario(request, errors, &stop_requested(), o.validation_csv.empty() ? nullptr : &rows, watch);
  if (!tuning) return report_errors(errors);
  const bool interrupted = tuning->validation && !tuning->validation->complete;
  if (tuning->validation && !o.validation_csv.empty()) {
    if (const std::string why = write_whole_file(o.validation_csv, rows); !why.empty()) {
      return report_write_failure("--validation-csv", o.validation_csv, why);
    }
  }
  if (o.json) {
    std::cout << io::tune_scenario_json(*tuning).dump(2) << "\n";
  } else {
    std::cout << problem_text(*tuning) << (tuning->validation ? validation_text(*tuning->validation) : "");
  }
  return interrupted ? interrupted_status() : kExitOk;
}

}  // namespace impctl::app
