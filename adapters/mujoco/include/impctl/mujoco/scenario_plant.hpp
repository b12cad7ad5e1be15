#pragma once
// A contact scenario's MuJoCo plant (mujoco_plant.hpp): the planar task's arm made from its
// closed forms' parameters (or robot.model when it is an MJCF), a robot scenario's from
// robot.mjcf (or robot.model when it is an MJCF), with the tool, the wall and the plant step.

#include <memory>

#include "impctl/param_error.hpp"
#include "impctl/sim/planar_scenario.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/robot_scenario.hpp"

namespace impctl::mujoco {

/// Exactly one of planar, robot non-null. Null with errors naming the field (robot.model,
/// robot.mjcf, robot.site).
std::unique_ptr<Plant> make_mujoco_plant(const PlanarScenario* planar, const RobotScenario* robot, ParamErrors& errors);

/// The same, for a sweep's plant maker (yaml::PlantMaker): the first error thrown as
/// std::invalid_argument (the sweep records it as the point's status).
std::unique_ptr<Plant> make_mujoco_plant_or_throw(const PlanarScenario* planar, const RobotScenario* robot);

}  // namespace impctl::mujoco
