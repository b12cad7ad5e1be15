#include "impctl/yaml/initial_scenario_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "impctl/robot_files/load_robot.hpp"

namespace impctl::yaml {

namespace {

namespace fs = std::filesystem;

// v to `decimals` places, trailing zeros dropped, no negative zero
std::string fixed(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  double r = std::round(v * scale) / scale;
  if (r == 0.0) r = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, r);
  std::string s = buffer;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string list(const Eigen::VectorXd& v, int decimals) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fixed(v(i), decimals);
  return s + "]";
}

std::string three(const Eigen::Vector3d& v, int decimals) { return list(Eigen::VectorXd(v), decimals); }

// three significant figures, written out (4400, not 4.4e+03)
std::string figures(double v) {
  if (v == 0.0 || !std::isfinite(v)) return format_number(v);
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(v))) - 2.0);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", std::round(v / unit) * unit);
  return buffer;
}

bool is_urdf(const std::string& path) { return fs::path(path).extension() == ".urdf"; }

// the MJCF beside a URDF, of the same name, that has a site named `site`
std::string twin_of(const std::string& urdf, const std::string& site) {
  fs::path xml = fs::path(urdf);
  xml.replace_extension(".xml");
  std::error_code ec;
  if (!fs::exists(xml, ec)) return "";
  robot_files::RobotSource source;
  source.model = xml.string();
  source.site = site;
  return robot_files::load_robot(source).ok() ? xml.string() : std::string();
}

std::string text_of(const InitialScenarioFile& f, const InitialScenarioRequest& req, const RobotModel& model) {
  const InitialScenario& s = f.scenario;
  const int n = model.joint_count();
  const bool rotation = req.axes.has_orientation();
  const double w = req.natural_frequency, zeta = req.damping_ratio;
  std::ostringstream y;
  y << "# A first scenario for " << f.model << ", written by `impctl init` (docs/robots.md, \"Your own arm\").\n"
    << "# The wall-and-slide task of the paper's Fig. 4 in " << (rotation ? "6-D" : "3-D")
    << ": the end effector approaches a wall " << fixed(req.wall_distance, 4) << " m in front of it,\n"
    << "# x_0 presses " << fixed(req.depth, 4) << " m beyond it and slides " << fixed(req.slide_length, 4)
    << " m along it and back. Every choice is a rule of\n"
    << "# include/impctl/sim/initial_scenario.hpp; edit any key (docs/parameters.md lists them all).\n";
  y << "robot:\n  model: " << f.model << "\n";
  if (!f.tip.empty()) y << "  tip: " << f.tip << "\n";
  if (!f.site.empty()) y << "  site: " << f.site << "\n";
  if (!f.mjcf.empty() && is_urdf(f.model)) {
    y << "  mjcf: " << f.mjcf << "        # the same arm for --plant mujoco\n  mjcf_site: " << f.mjcf_site << "\n";
  } else if (f.mjcf.empty()) {
    y << "  # no MJCF of this arm was found beside it: --plant mujoco needs robot.mjcf (an .xml, robot.mjcf_site)\n";
  }
  y << "task:\n  axes: " << req.axes.to_string() << "\n"
    << "  slide_direction: " << three(s.slide_W, 12) << "   # z x n: horizontal, along the wall\n"
    << "  slide_length: " << fixed(req.slide_length, 4) << "      # m\n"
    << "  depth: " << fixed(req.depth, 4) << "             # x_0 beyond the wall [m]\n"
    << "  period: 2.0\n  start_time: 0.1\n"
    << "  approach_time: 0.2      # s: x_0 ramps in and out; the metrics count in the hold between the ramps\n";
  y << "impedance:                # w = " << fixed(w, 3) << " rad/s, zeta = " << fixed(zeta, 3)
    << ": M from the arm's apparent mass at the start\n";
  const auto diagonal = [&](double t, double r) {
    std::string out = "[";
    for (int i = 0; i < req.axes.size(); ++i) out += (i ? ", " : "") + figures(req.axes.row(i) < 3 ? t : r);
    return out + "]";
  };
  const double Mt = s.mass_translation, Mr = s.mass_rotation;
  y << "  mass: " << diagonal(Mt, Mr) << "   # kg" << (rotation ? ", kg m^2" : "")
    << ": Lambda's largest principal value " << figures(s.lambda_translation) << " kg"
    << (rotation ? " (rotation " + figures(s.lambda_rotation) + " kg m^2)" : "") << ", rounded up\n"
    << "  damping: " << diagonal(2 * zeta * Mt * w, 2 * zeta * Mr * w) << "   # 2 zeta M w\n"
    << "  stiffness: " << diagonal(Mt * w * w, Mr * w * w) << "   # M w^2\n";
  y << "wall:\n  point: " << three(s.wall_point_W, 4) << "   # " << fixed(req.wall_distance, 4)
    << " m in front of the start's p_WE " << three(s.X_WE.translation(), 4) << "\n"
    << "  normal: " << three(s.approach_W, 12) << "\n  stiffness: 2.0e4           # N/m\n";
  y << "simulation:\n  duration: 4.0\n  plant_step: 1.0e-4\n  control_period: 1.0e-3\n";
  const double wi = s.inner_loop_frequency;
  for (const char* method : {"pb", "im"}) {
    y << method << ":                      # the inner loop: " << fixed(wi, 3)
      << " rad/s per unit inertia, critically damped\n"
      << "  p_gain: " << figures(wi * wi) << "\n  d_gain: " << figures(2 * wi) << "\n  acceleration_feedforward: true\n";
  }
  if (s.redundant) {
    y << "null_space:               # " << n << " joints, " << req.axes.size()
      << " task coordinates: the posture held in the null space (DB-IC)\n"
      << "  enabled: true\n  stiffness: 10            # N m/rad\n  damping: 2               # N m s/rad\n"
      << "ik:\n  posture_gain: 0.01       # PB-IC, IM-IC: 1 % of the posture error per cycle\n";
  }
  y << "guard:                    # the file's limits: torque";
  bool velocities = true;
  Eigen::VectorXd effort(n), velocity(n);
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    effort(i) = j.effort_max;
    velocity(i) = j.velocity_max;
    velocities = velocities && std::isfinite(j.velocity_max);
  }
  y << (velocities ? " and velocity (the joint reference's rate)" : "") << "; the joints' ranges by default\n"
    << "  enabled: true\n";
  if (effort.allFinite()) y << "  max_torque: " << list(effort, 4) << "\n";
  if (velocities) y << "  max_reference_rate: " << list(velocity, 4) << "\n";
  y << "  max_torque_rate: 1000     # N m/s (libfranka's): set your robot's\n";
  y << "start:                    # " << s.start_rule << ";\n"
    << "                          # J_task's singular values " << figures(s.sigma_min) << " to " << figures(s.sigma_max)
    << " m (rotations times " << fixed(kRotationLength, 2) << " m), condition " << figures(s.sigma_max / s.sigma_min) << "\n"
    << "  q: " << list(s.q_start, 10) << "\n";
  return y.str();
}

}  // namespace

std::optional<InitialScenarioFile> initial_scenario_file(const InitialScenarioOptions& options, ParamErrors& errors,
                                                         const std::string& prefix) {
  const std::size_t before = errors.size();
  InitialScenarioFile f;
  f.model = options.model;
  const bool urdf = is_urdf(options.model);
  if (options.model == robot_files::kPaperTwoLink) {
    errors.push_back({"model", options.model,
                      "must be a robot file (.urdf or .xml): the paper's arm has its scenario, configs/paper-2d-nominal.yaml"});
    return std::nullopt;
  }
  robot_files::RobotSource source;
  source.model = options.model;
  source.tip = options.tip;
  source.site = options.site;
  robot_files::RobotLoadResult loaded = robot_files::load_robot(source, prefix);
  for (const ParamError& e : loaded.errors) errors.push_back(e);
  if (errors.size() > before) return std::nullopt;
  f.notes = loaded.notes;
  f.tip = urdf ? options.tip : "";
  f.site = urdf ? "" : options.site;
  if (options.mjcf == "none") {
    f.mjcf.clear();
  } else if (!options.mjcf.empty()) {
    f.mjcf = options.mjcf;
    f.mjcf_site = options.mjcf_site.empty() ? (urdf ? options.tip : options.site) : options.mjcf_site;
    robot_files::RobotSource twin;
    twin.model = f.mjcf;
    twin.site = f.mjcf_site;
    const robot_files::RobotLoadResult t = robot_files::load_robot(twin, prefix + "mjcf: ");
    for (const ParamError& e : t.errors) errors.push_back({prefix + "mjcf", f.mjcf, e.message()});
    if (t.ok()) {
      const std::string mismatch = joint_mismatch(loaded.model->joints(), f.model, t.model->joints(), f.mjcf);
      if (!mismatch.empty()) errors.push_back({prefix + "mjcf", f.mjcf, "must be the same arm as " + f.model + ": " + mismatch});
    }
  } else if (urdf) {
    f.mjcf = twin_of(options.model, options.tip);
    f.mjcf_site = f.mjcf.empty() ? "" : options.tip;
  } else {
    f.mjcf = options.model;  // an MJCF is its own plant
    f.mjcf_site = options.site;
  }
  if (errors.size() > before) return std::nullopt;
  InitialScenarioRequest req = options.request;
  req.robot = loaded.model;
  req.poses = loaded.poses;
  std::optional<InitialScenario> s = make_initial_scenario(req, errors, prefix);
  if (!s) return std::nullopt;
  f.scenario = *s;
  f.text = text_of(f, req, *loaded.model);
  return f;
}

}  // namespace impctl::yaml
