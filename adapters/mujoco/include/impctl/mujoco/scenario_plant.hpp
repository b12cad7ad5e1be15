#pragma once
// A contact scenario's MuJoCo plant (mujoco_plant.hpp): the arm from robot.mjcf, or robot.model
// when it is an MJCF, or made from the closed forms' parameters when it is paper-two-link; with
// the tool, the wall and the plant step.

#include <memory>

#include "impctl/param_error.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/robot_scenario.hpp"

namespace impctl::mujoco {

/// Null with errors naming the field (robot.model, robot.mjcf, robot.site); the plant's arm must
/// be robot.model's, joint for joint.
std::unique_ptr<Plant> make_mujoco_plant(const RobotScenario& scenario, ParamErrors& errors);

/// The same, for a sweep's plant maker (yaml::PlantMaker): the first error thrown as
/// std::invalid_argument (the sweep records it as the point's status).
std::unique_ptr<Plant> make_mujoco_plant_or_throw(const RobotScenario& scenario);

}  // namespace impctl::mujoco
