// impctl robot: what impctl reads from a robot model, and its terms at one configuration: the
// joints and their limits, the bodies and masses, the end effector's pose, J, H, h and the
// task-space inertia Lambda with its principal axes (schema impctl.robot/1).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "impctl/json/robot_json.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/robot_files/robot_query.hpp"
#include "impctl/version.hpp"
#include "output.hpp"

namespace impctl::app {

namespace {

/// v, with what rounds to zero printed as 0 (not -0.0000)
double display(double v, int decimals) { return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v; }

std::string vector_text(const Eigen::VectorXd& v, int decimals = 4) {
  std::string s = "(";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fixed(display(v(i), decimals), decimals);
  return s + ")";
}

void print_matrix(const std::string& title, const Eigen::MatrixXd& m, const std::vector<std::string>& row_names) {
  std::cout << title << "\n";
  for (int r = 0; r < m.rows(); ++r) {
    char name[32];
    std::snprintf(name, sizeof name, "  %-6s", row_names.empty() ? "" : row_names[static_cast<std::size_t>(r)].c_str());
    std::cout << name;
    for (int c = 0; c < m.cols(); ++c) {
      char cell[32];
      std::snprintf(cell, sizeof cell, " %10.4f", display(m(r, c), 4));
      std::cout << cell;
    }
    std::cout << "\n";
  }
}

// the joints' table, numbered from 1, and the file's named poses (an MJCF's keyframes: --at takes
// one, impctl init starts from "home")
void print_joints(const RobotModel& model, const std::vector<NamedPose>& poses) {
  char line[256];
  std::snprintf(line, sizeof line, "%-3s %-16s %-10s %12s %12s %12s %12s\n", "#", "joint", "type", "min", "max",
                "velocity", "effort");
  std::cout << line;
  for (int i = 0; i < model.joint_count(); ++i) {
    const JointInfo& ji = model.joints()[static_cast<std::size_t>(i)];
    const auto limit = [](double v) { return std::isfinite(v) ? fixed(v, 4) : std::string("-"); };
    std::snprintf(line, sizeof line, "%-3d %-16s %-10s %12s %12s %12s %12s\n", i + 1, ji.name.c_str(),
                  joint_type_name(ji.type), limit(ji.position_min).c_str(), limit(ji.position_max).c_str(),
                  limit(ji.velocity_max).c_str(), limit(ji.effort_max).c_str());
    std::cout << line;
  }
  std::cout << "(limits in rad, rad/s, N m for revolute joints; m, m/s, N for prismatic; - : none given)\n\n";
  for (const NamedPose& pose : poses) std::cout << "named pose " << pose.name << ": q = " << vector_text(pose.q) << "\n";
  if (!poses.empty()) std::cout << "\n";
}

}  // namespace

int run_robot(const RobotOptions& o) {
  ParamErrors errors;
  robot_files::RobotQuery query;
  query.source = {o.model, o.tip, o.site, o.base, std::nullopt, {}};
  query.task = o.task;
  if (!o.gravity.empty()) {
    const std::vector<double> g = parse_list(o.gravity, "--gravity", errors);
    if (g.size() != 3) errors.push_back({"--gravity", o.gravity, "must be three numbers gx,gy,gz [m/s^2]"});
    if (errors.empty()) query.source.gravity_W = Eigen::Vector3d(g[0], g[1], g[2]);
  }
  if (!o.armature.empty()) query.source.armature = parse_list(o.armature, "--armature", errors);
  if (!o.at.empty()) query.at = parse_list(o.at, "--at", errors);
  if (!errors.empty()) return report_errors(errors);
  const robot_files::RobotQueryResult resolved = robot_files::resolve_robot_query(query, "--");
  if (!resolved.ok()) return report_errors(resolved.errors);
  const RobotModel& model = *resolved.model;
  const int n = model.joint_count();
  const JointVector& q = resolved.q;
  const TaskAxes& axes = resolved.axes;

  if (o.json) {
    std::cout << robot_json(model, resolved.backend, q, axes, resolved.poses).dump(2) << "\n";
    return kExitOk;
  }

  RobotData d = model.make_data();
  model.compute(q, JointVector::Zero(n), d);
  const TaskSpaceInertia lambda = task_space_inertia(d, axes);
  const bool singular = lambda.inverse_condition < kSingularInverseCondition;
  double total_mass = 0.0;
  for (const BodyInfo& b : model.bodies()) total_mass += b.mass;

  std::cout << "impctl " << kVersion << " (" << kGitCommit << "): a robot model as impctl reads it\n";
  std::cout << "model: " << model.source() << " (" << resolved.backend << "), base " << model.base_frame()
            << ", end effector " << model.tip_frame() << ", " << n << " joints\n";
  std::cout << "gravity_W = " << vector_text(model.gravity_W(), 2) << " m/s^2; moving mass " << fixed(total_mass, 3)
            << " kg\n\n";
  print_joints(model, resolved.poses);
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %10s   %s\n", "body", "mass [kg]", "centre of mass in the body's frame [m]");
  std::cout << line;
  for (const BodyInfo& b : model.bodies()) {
    std::snprintf(line, sizeof line, "%-16s %10.4f   %s\n", b.name.c_str(), b.mass, vector_text(b.com_B).c_str());
    std::cout << line;
  }
  std::cout << "\nat q = " << vector_text(q) << (o.at.empty() ? " (mid-range; --at to choose)" : "") << "\n";
  std::cout << "p_WE [m] = " << vector_text(d.X_WE.translation()) << "\n";
  print_matrix("R_WE =", d.X_WE.linear(), {});
  print_matrix("J_WE (V_WE = J_WE qdot; rows [m/s] then [rad/s] per joint unit):", d.J_WE, {"vx", "vy", "vz", "wx", "wy", "wz"});
  print_matrix("H [kg m^2]:", d.H, {});
  std::cout << "h at rest (gravity) [N m] = " << vector_text(d.h) << "\n\n";
  std::cout << "task-space inertia Lambda = (J H^-1 J^T)^-1 on " << axes.to_string() << ":\n";
  if (singular) {
    std::cout << "  singular here (inverse condition " << format_number(lambda.inverse_condition)
              << "): the arm cannot move along every task axis at this q\n";
    return kExitOk;
  }
  std::vector<std::string> names;
  for (int i = 0; i < axes.size(); ++i) names.push_back(task_axis_name(axes.axis(i)));
  print_matrix("Lambda [kg, kg m^2]:", lambda.lambda, names);
  std::cout << "principal axes (heaviest first):\n";
  for (int i = 0; i < axes.size(); ++i) {
    std::cout << "  " << fixed(lambda.principal_values(i), 4) << " along " << vector_text(lambda.principal_axes.col(i), 3)
              << "\n";
  }
  return kExitOk;
}

}  // namespace impctl::app
