#include "impctl/json/scene_json.hpp"

#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/task_axes.hpp"

namespace impctl::io {

namespace {

nlohmann::json arm_json(const RobotFileName& file, const std::shared_ptr<const RobotModel>& model) {
  nlohmann::json j;
  j["model"] = file.model.empty() ? "closed forms (Eq. 25)" : file.model;
  if (!file.tip.empty()) j["tip"] = file.tip;
  if (!file.site.empty()) j["site"] = file.site;
  nlohmann::json joints = nlohmann::json::array();
  for (const JointInfo& info : model->joints()) joints.push_back(info.name);
  j["joints"] = joints;
  return j;
}

}  // namespace

nlohmann::json scene_json(const PlanarScenario& s) {
  const TaskAxes axes = TaskAxes::planar_xy();
  nlohmann::json task_axes = nlohmann::json::array();
  for (int i = 0; i < axes.size(); ++i) task_axes.push_back(task_axis_name(axes.axis(i)));
  // the closed forms' joint names are PlanarTwoLinkModel's, the same as models/two_link.*
  const auto model_or_closed_forms = [](const std::shared_ptr<const RobotModel>& m, const PlanarTwoLinkParams& p) {
    return m ? m : std::make_shared<const PlanarTwoLinkModel>(p);
  };
  return {{"robot", arm_json(s.robot_file, model_or_closed_forms(s.robot_model, s.robot))},
          {"controller_model", arm_json(s.controller_file, model_or_closed_forms(s.controller_robot_model, s.controller_model))},
          {"task_axes", task_axes},
          {"wall",
           {{"point", {s.wall.point.x(), s.wall.point.y()}},
            {"normal", {s.wall.normal.x(), s.wall.normal.y()}},
            {"stiffness", s.wall.stiffness},
            {"damping", s.wall.damping}}}};
}

}  // namespace impctl::io
