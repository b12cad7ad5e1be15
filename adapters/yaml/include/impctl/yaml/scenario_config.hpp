#pragma once
// Loading a contact scenario (configs/*.yaml but paper-1d.yaml) from YAML, with overrides: the
// one loader of the one scenario type (robot_scenario.hpp), for the paper's planar task and any
// arm alike.
//
// robot.model (a URDF through KDL, an MJCF through MuJoCo, or paper-two-link: the paper's arm
// from its closed forms, whose parameters are robot.link1_length and the rest), task.axes, and
// start.q or start.x are required. The arm's joint count n and the task's size m (task.axes)
// size what follows: n x n gains, m x m impedance, per-joint lists of n. controller_model.*
// defaults to robot.*, controller_tool.* to tool.*: a file states how the controllers' belief
// differs. The guard's per-joint limits default to the model's (GuardParams::for_model).
// Matrices are a number (times the identity), a diagonal or full rows. A key of the old planar
// layout (task.x_outside, ...) is an error that names the key replacing it.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/field_info.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml {

/// Every key of a scenario file, with unit, bounds and meaning.
const std::vector<FieldInfo>& scenario_fields();

/// The keys of the old planar layout, each with what replaces it.
const std::vector<std::pair<std::string, std::string>>& retired_scenario_keys();

struct ScenarioLoadResult {
  RobotScenario scenario;
  ParamErrors errors;
  /// legal but likely unstable in discrete time (impctl/sampling.hpp); only when errors is empty
  ParamErrors warnings;
  bool ok() const { return errors.empty(); }
};

class ScenarioSource {
 public:
  /// the file's text, read once (an error naming `scenario` when it cannot be read)
  static ScenarioSource from_file(const std::string& path);
  static ScenarioSource from_string(std::string_view yaml_text, std::string origin = "<string>");
  /// RobotScenario::paper_nominal() as its YAML (configs/paper-2d-nominal.yaml's scenario)
  static ScenarioSource paper_nominal();
  ScenarioLoadResult load(const std::vector<Override>& overrides = {}) const;
  const std::string& origin() const { return origin_; }
  /// why the file could not be read (field `scenario`); empty when it was
  const ParamErrors& read_errors() const { return source_errors_; }
  /// the files its `base:` chain read, nearest first (inputs too: an output must not overwrite them)
  const std::vector<std::string>& base_files() const { return base_files_; }

 private:
  std::string text_;
  std::string origin_;
  ParamErrors source_errors_;
  std::vector<std::string> base_files_;
};

/// A scenario as YAML text (every key), readable back by ScenarioSource.
std::string to_yaml(const RobotScenario& scenario);

}  // namespace impctl::yaml
