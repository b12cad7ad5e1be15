#pragma once
// `impctl robot` and impctl.robot() ask the same question: this model, at this configuration, on
// these task axes. resolve_robot_query loads the model and checks the configuration and the axes,
// naming each problem by the caller's option names (`--at[3]` on the command line, `at[3]` in
// Python).

#include <optional>
#include <string>
#include <vector>

#include "impctl/robot/task_axes.hpp"
#include "impctl/robot_files/load_robot.hpp"

namespace impctl::robot_files {

struct RobotQuery {
  RobotSource source;
  std::optional<std::vector<double>> at;  ///< q1..qn [rad or m]; empty: the middle of each joint's range (0 if unlimited)
  std::string task;                       ///< "x,y,z"; empty: x,y,z (x,y for fewer than 3 joints)
};

struct RobotQueryResult {
  std::shared_ptr<const RobotModel> model;
  std::string backend;
  JointVector q;
  TaskAxes axes = TaskAxes::translation();
  std::vector<NamedPose> poses;  ///< the file's named poses (an MJCF's keyframes)
  ParamErrors errors;  ///< fields: "model", or `option_prefix` + tip, site, base, armature, gravity, at, at[i], task
  bool ok() const { return errors.empty(); }
};

RobotQueryResult resolve_robot_query(const RobotQuery& query, const std::string& option_prefix);

}  // namespace impctl::robot_files
