#pragma once
// The impctl.simulate/2 document (impctl simulate --json), one builder for every kind of
// scenario: the build, the schema, the scenario file and its resolved YAML, what the task adds
// (the scene and the task's axes), and per run its method, key,
// sample count, plant and metrics (to_json(RunMetrics), analysis_json.hpp).

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "impctl/method.hpp"
#include "impctl/sim/simulation.hpp"

namespace impctl::io {

/// `context`: an object whose members join the document's top level (none may be one of its
/// own keys: impctl, schema, scenario_file, scenario_yaml, runs; else std::invalid_argument).
nlohmann::json simulate_json(const std::string& scenario_file, const std::string& scenario_yaml,
                             const nlohmann::json& context, const std::vector<std::pair<Method, SimulationResult>>& runs,
                             const std::string& plant);

}  // namespace impctl::io
