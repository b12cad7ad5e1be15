#pragma once
// Loading a planar contact scenario (configs/paper-2d-*.yaml) from YAML, with overrides.
//
// Every key is optional; what a file leaves out is the paper's nominal scenario
// (PlanarScenario::paper_nominal()). controller_model.* defaults to the robot.* values, so a
// file states only how the controller's belief differs from the true arm. Matrices are given
// as a number (times the identity), a diagonal [a, b] or a full [[a, b], [c, d]].

#include <string>
#include <string_view>
#include <vector>

#include "impctl/sim/planar_scenario.hpp"
#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml {

/// Every key of a scenario file, with unit and meaning.
const std::vector<FieldInfo>& scenario_fields();

struct ScenarioLoadResult {
  PlanarScenario scenario = PlanarScenario::paper_nominal();
  ParamErrors errors;
  /// legal but likely unstable in discrete time (impctl/sampling.hpp); only when errors is empty
  ParamErrors warnings;
  bool ok() const { return errors.empty(); }
};

class ScenarioSource {
 public:
  static ScenarioSource from_file(const std::string& path);
  static ScenarioSource from_string(std::string_view yaml_text, std::string origin = "<string>");
  ScenarioLoadResult load(const std::vector<Override>& overrides = {}) const;

 private:
  std::string text_;
  std::string origin_;
  ParamErrors source_errors_;
};

/// A scenario as YAML text (every key), readable back by ScenarioSource.
std::string to_yaml(const PlanarScenario& scenario);

}  // namespace impctl::yaml
