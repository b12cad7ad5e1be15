// impctl init: a commented scenario for an arm from its robot file (the rules of
// impctl/sim/initial_scenario.hpp, the text of impctl/yaml/initial_scenario_file.hpp), written
// whole or not at all, and the commands that run it.

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "impctl/yaml/initial_scenario_file.hpp"
#include "output.hpp"
#include "output_file.hpp"

namespace impctl::app {

namespace {

std::optional<Eigen::Vector3d> parse_axis(const std::string& text, ParamErrors& errors) {
  if (text.empty()) return std::nullopt;
  const std::string names[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    for (const double sign : {1.0, -1.0}) {
      if (text == (sign < 0 ? "-" : "") + names[i] || text == "+" + names[i]) {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        v(i) = sign;
        return v;
      }
    }
  }
  const std::vector<double> v = parse_list(text, "--wall-axis", errors);
  if (v.size() == 3) return Eigen::Vector3d(v[0], v[1], v[2]);
  errors.push_back({"--wall-axis", text, "must be x, y, z, -x, -y, -z or a direction nx,ny,nz in the base frame"});
  return std::nullopt;
}

}  // namespace

int run_init(const InitOptions& o) {
  ParamErrors errors;
  yaml::InitialScenarioOptions options = o.scenario;
  InitialScenarioRequest& req = options.request;
  if (const std::optional<TaskAxes> axes = TaskAxes::parse(o.task)) {
    req.axes = *axes;
  } else {
    errors.push_back({"--task", o.task, "must be x,y,z or x,y,z,rx,ry,rz"});
  }
  req.approach_W = parse_axis(o.wall_axis, errors);
  const std::string output =
      o.output.empty() ? std::filesystem::path(options.model).stem().string() + "-wall.yaml" : o.output;
  std::error_code ec;
  if (!o.force && output != "-" && std::filesystem::exists(output, ec)) {
    errors.push_back({"--output", output, "exists: give another name, or --force to replace it"});
  }
  if (!errors.empty()) return report_errors(errors);
  const std::optional<yaml::InitialScenarioFile> f = yaml::initial_scenario_file(options, errors);
  if (!f) return report_errors(errors);
  if (output == "-") {
    std::cout << f->text;
    return kExitOk;
  }
  OutputFile out(output);
  out.write(f->text);
  if (const std::string why = out.commit(); !why.empty()) return report_write_failure("--output", output, why);
  const InitialScenario& s = f->scenario;
  std::string q;
  for (int i = 0; i < s.q_start.size(); ++i) q += (i ? "," : "") + format_number(s.q_start(i));
  std::cout << "wrote " << output << ": " << options.model << " pressing a wall " << format_number(req.wall_distance)
            << " m in front of its end effector\n"
            << "start: " << s.start_rule << "\n"
            << "       q = (" << q << "), J_task's singular values " << fixed(s.sigma_min, 3) << " to "
            << fixed(s.sigma_max, 3) << " m\n"
            << "impedance: M = " << format_number(s.mass_translation) << " kg"
            << (req.axes.has_orientation() ? " and " + format_number(s.mass_rotation) + " kg m^2" : "")
            << " (the arm's apparent mass, rounded up), w = " << format_number(req.natural_frequency)
            << " rad/s, zeta = " << format_number(req.damping_ratio) << "\n\n"
            << "next:\n"
            << "  impctl simulate " << output << "                   # DB-IC, PB-IC, IM-IC on the built-in plant\n";
  if (!f->mjcf.empty()) std::cout << "  impctl simulate " << output << " --plant mujoco    # on MuJoCo\n";
  const std::string end = f->tip.empty() ? " --site " + f->site : " --tip " + f->tip;
  std::cout << "  impctl robot " << options.model << end << " --at " << q << " --task " << req.axes.to_string()
            << "   # the arm at the start: J, H, Lambda\n"
            << "  impctl tune --scenario " << output
            << " --uncertainty eps_M=-0.3:0.3   # each method's gains, proven stable over a 30 % mass error\n";
  return kExitOk;
}

}  // namespace impctl::app
