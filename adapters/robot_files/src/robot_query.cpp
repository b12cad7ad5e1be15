#include "impctl/robot_files/robot_query.hpp"

#include <cmath>

namespace impctl::robot_files {

RobotQueryResult resolve_robot_query(const RobotQuery& query, const std::string& option_prefix) {
  RobotQueryResult r;
  RobotLoadResult loaded = load_robot(query.source, "");
  // the loader's fields are the caller's options here: tip -> --tip (the model is an argument)
  for (ParamError& e : loaded.errors) {
    if (e.field != "model") e.field = option_prefix + e.field;
  }
  r.errors = std::move(loaded.errors);
  if (!r.errors.empty()) return r;
  r.model = loaded.model;
  r.backend = loaded.backend;
  r.poses = loaded.poses;
  const RobotModel& model = *r.model;
  const int n = model.joint_count();
  r.q = JointVector(n);
  for (int i = 0; i < n; ++i) {
    const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
    r.q(i) = std::isfinite(j.position_min) && std::isfinite(j.position_max) ? 0.5 * (j.position_min + j.position_max) : 0.0;
  }
  const std::string at = option_prefix + "at";
  if (query.at) {
    const std::vector<double>& given = *query.at;
    if (static_cast<int>(given.size()) != n) {
      std::string text;
      for (std::size_t i = 0; i < given.size(); ++i) text += (i ? "," : "") + format_number(given[i]);
      r.errors.push_back({at, text, "must give " + std::to_string(n) + " joint values q1,...,q" + std::to_string(n)});
    } else {
      for (int i = 0; i < n; ++i) {
        const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
        const double v = given[static_cast<std::size_t>(i)];
        if (!std::isfinite(v)) {
          r.errors.push_back({joint_entry(at, i), format_number(v), "must be a finite number"});
        } else if (v < j.position_min || v > j.position_max) {
          r.errors.push_back({joint_entry(at, i), format_number(v),
                              "must lie within " + j.name + "'s limits [" + format_number(j.position_min) + ", " +
                                  format_number(j.position_max) + "] " +
                                  (j.type == JointType::kRevolute ? "rad" : "m")});
        }
        r.q(i) = v;
      }
    }
  }
  const std::string task = query.task.empty() ? (n >= 3 ? "x,y,z" : "x,y") : query.task;
  if (const std::optional<TaskAxes> axes = TaskAxes::parse(task)) {
    r.axes = *axes;
  } else {
    r.errors.push_back({option_prefix + "task", task, "must list task axes from x,y,z,rx,ry,rz, each at most once"});
  }
  return r;
}

}  // namespace impctl::robot_files
