#pragma once
// Loading a contact scenario for any arm (configs/panda-wall*.yaml) from YAML, with overrides.
//
// A scenario file is this kind when it gives task.axes (the planar scenario's axes are fixed).
// robot.model (a URDF through KDL or an MJCF through MuJoCo) and start.q are required; the
// arm's joint count n and the task's size m (task.axes) size what follows: n x n gains, m x m
// impedance, per-joint lists of n. controller_model.* defaults to robot.*, controller_tool.* to
// tool.*: a file states how the controllers' belief differs. The guard's per-joint limits
// default to the model's (GuardParams::for_model).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/field_info.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml {

/// Every key of a robot scenario file, with unit and meaning.
const std::vector<FieldInfo>& robot_scenario_fields();

struct RobotScenarioLoadResult {
  RobotScenario scenario;
  ParamErrors errors;
  bool ok() const { return errors.empty(); }
};

/// The text of a scenario file; nullopt with an error naming `scenario` when it cannot be read.
std::optional<std::string> read_scenario_text(const std::string& path, ParamErrors& errors);

/// The text names task.axes: a robot scenario, not the planar one.
bool is_robot_scenario(std::string_view yaml_text);

RobotScenarioLoadResult load_robot_scenario(std::string_view yaml_text, const std::string& origin,
                                            const std::vector<Override>& overrides = {});

/// The scenario as YAML text (every key), readable back.
std::string to_yaml(const RobotScenario& scenario);

}  // namespace impctl::yaml
