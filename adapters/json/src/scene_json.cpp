#include "impctl/json/scene_json.hpp"

#include "impctl/robot/task_axes.hpp"

namespace impctl::io {

namespace {

nlohmann::json arm_json(const RobotFileName& file, const RobotModel& model) {
  nlohmann::json j;
  j["model"] = file.model;
  if (!file.tip.empty()) j["tip"] = file.tip;
  if (!file.site.empty()) j["site"] = file.site;
  nlohmann::json joints = nlohmann::json::array();
  for (const JointInfo& info : model.joints()) joints.push_back(info.name);
  j["joints"] = joints;
  return j;
}

}  // namespace

nlohmann::json scene_json(const RobotScenario& s) {
  nlohmann::json task_axes = nlohmann::json::array();
  for (int i = 0; i < s.axes.size(); ++i) task_axes.push_back(task_axis_name(s.axes.axis(i)));
  const RobotModel& belief = s.controller_robot_model ? *s.controller_robot_model : *s.robot_model;
  const auto xyz = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  return {{"robot", arm_json(s.robot_file, *s.robot_model)},
          {"controller_model", arm_json(s.controller_file, belief)},
          {"task_axes", task_axes},
          {"wall",
           {{"point", xyz(s.wall.point)},
            {"normal", xyz(s.wall.normal)},
            {"stiffness", s.wall.stiffness},
            {"damping", s.wall.damping}}}};
}

}  // namespace impctl::io
