#pragma once
// The scene of a planar contact run as JSON: the arms (closed forms or a robot model file, and
// their joint names), the task's axes and the wall. `impctl simulate --json` and the Python
// package's impctl.scene() print it, so that a report draws the wall where the run put it
// instead of parsing a scenario's YAML.

#include <nlohmann/json.hpp>

#include "impctl/sim/planar_scenario.hpp"

namespace impctl::io {

/// {"robot": {...}, "controller_model": {...}, "task_axes": ["x", "y"], "wall": {...}}
nlohmann::json scene_json(const PlanarScenario& scenario);

}  // namespace impctl::io
