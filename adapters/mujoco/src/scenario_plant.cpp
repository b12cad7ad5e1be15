#include "impctl/mujoco/scenario_plant.hpp"

#include <stdexcept>

#include "impctl/mujoco/mujoco_plant.hpp"

namespace impctl::mujoco {

namespace {
bool is_mjcf(const std::string& path) { return path.size() > 4 && path.compare(path.size() - 4, 4, ".xml") == 0; }
}  // namespace

std::unique_ptr<Plant> make_mujoco_plant(const RobotScenario& s, ParamErrors& errors) {
  MujocoPlantSpec spec;
  spec.wall = s.wall;
  spec.step = s.simulation.plant_step;
  spec.tool = s.tool;
  const PlanarTwoLinkParams* two_link = two_link_params(s.robot_model.get());
  if (s.mujoco_file.model.empty() && two_link != nullptr) {
    // the paper's arm: its MJCF made from the closed forms' parameters
    const PlanarTwoLinkParams& p = *two_link;
    const auto inertia = [](double m, double l, double ratio) { return m * (ratio * l) * (ratio * l); };
    spec.mjcf_text = planar_two_link_mjcf(
        p.link1_length, p.link2_length, p.link1_mass, p.link2_mass, p.end_mass, p.link1_com_ratio, p.link2_com_ratio,
        inertia(p.link1_mass, p.link1_length, p.link1_gyration_ratio),
        inertia(p.link2_mass, p.link2_length, p.link2_gyration_ratio), p.gravity);
    spec.site = "tip";
  } else {
    spec.mjcf_path = !s.mujoco_file.model.empty() ? s.mujoco_file.model
                     : is_mjcf(s.robot_file.model) ? s.robot_file.model
                                                   : std::string();
    if (spec.mjcf_path.empty()) {
      errors.push_back({"robot.mjcf", "(missing)",
                        "the MuJoCo plant needs the arm as an MJCF: robot.model is '" + s.robot_file.model +
                            "'; give robot.mjcf (e.g. models/panda.xml)"});
      return nullptr;
    }
    spec.site = !s.mujoco_file.site.empty() ? s.mujoco_file.site
                : !s.robot_file.site.empty() ? s.robot_file.site
                                             : s.robot_file.tip;
  }
  const std::size_t before = errors.size();
  std::unique_ptr<MujocoPlant> plant = MujocoPlant::make(spec, errors, "robot.");
  // the plant's errors name the keys the user gave: robot.mjcf and robot.mjcf_site when the MJCF
  // and its site came from them (MujocoPlant names its own fields model and site)
  for (std::size_t i = before; i < errors.size(); ++i) {
    if (errors[i].field == "robot.model" && !s.mujoco_file.model.empty()) errors[i].field = "robot.mjcf";
    if (errors[i].field == "robot.site" && !s.mujoco_file.site.empty()) errors[i].field = "robot.mjcf_site";
  }
  if (!plant) return nullptr;
  // the plant is the arm the controllers were made for: the same joints in the same order
  // (a robot.model overridden with robot.mjcf left at another arm's file would otherwise run
  // that other arm under controllers that believe it is this one)
  const std::string plant_key = s.mujoco_file.model.empty() ? "robot.model" : "robot.mjcf";
  const std::string why = joint_mismatch(plant->joints(), plant_key + " ('" + spec.mjcf_path + "')",
                                         s.robot_model->joints(), "robot.model ('" + s.robot_file.model + "')");
  if (!why.empty()) {
    errors.push_back({plant_key, "'" + spec.mjcf_path + "'",
                      "must be the MJCF of robot.model's arm, joint for joint (the MuJoCo plant simulates it): " + why +
                          "; set robot.mjcf to that arm's MJCF"});
    return nullptr;
  }
  return plant;
}

std::unique_ptr<Plant> make_mujoco_plant_or_throw(const RobotScenario& s) {
  ParamErrors errors;
  std::unique_ptr<Plant> plant = make_mujoco_plant(s, errors);
  if (!plant) throw std::invalid_argument(errors.empty() ? "the MuJoCo plant" : errors.front().message());
  return plant;
}

}  // namespace impctl::mujoco
