#pragma once
// The scene of a contact run as JSON: the arms (their model names and joints), the task's axes
// and the wall. `impctl simulate --json` and the Python package's impctl.scene() print it, so
// that a report draws the wall where the run put it instead of parsing a scenario's YAML.

#include <nlohmann/json.hpp>

#include "impctl/sim/robot_scenario.hpp"

namespace impctl::io {

/// {"robot": {"model", "tip"?, "site"?, "joints"}, "controller_model": {...}, "task_axes": ["x", "y"],
///  "wall": {"point": [x, y, z], "normal": [x, y, z], "stiffness", "damping"}}
nlohmann::json scene_json(const RobotScenario& scenario);

}  // namespace impctl::io
