#pragma once
// --plant builtin|mujoco: the plant a scenario runs on (impctl/sim/plant.hpp).

#include <memory>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/sim/plant.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/scenario_sweep.hpp"

namespace impctl::app {

bool plant_engine_known(const std::string& engine);

/// The MuJoCo plant of a scenario (adapters/mujoco's scenario_plant.hpp). Null with errors naming
/// the field.
std::unique_ptr<Plant> make_mujoco_plant(const RobotScenario& scenario, ParamErrors& errors);

/// For a sweep: null for the built-in plant; for mujoco, make_mujoco_plant whose errors are thrown.
yaml::PlantMaker plant_maker(const std::string& engine);

}  // namespace impctl::app
