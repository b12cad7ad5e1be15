#include "plants.hpp"

#include <stdexcept>

#include "impctl/mujoco/scenario_plant.hpp"

namespace impctl::app {

bool plant_engine_known(const std::string& engine) { return engine == "builtin" || engine == "mujoco"; }

std::unique_ptr<Plant> make_mujoco_plant(const RobotScenario& scenario, ParamErrors& errors) {
  return mujoco::make_mujoco_plant(scenario, errors);
}

yaml::PlantMaker plant_maker(const std::string& engine) {
  if (engine != "mujoco") return nullptr;
  return mujoco::make_mujoco_plant_or_throw;
}

}  // namespace impctl::app
