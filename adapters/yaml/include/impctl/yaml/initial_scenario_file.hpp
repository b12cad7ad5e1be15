#pragma once
// `impctl init MODEL`: a commented scenario for an arm from its robot file (the rules of
// impctl/sim/initial_scenario.hpp), as the YAML text a user edits and `impctl simulate` runs.
// The command and the tests call the same function.

#include <optional>
#include <string>

#include "impctl/param_error.hpp"
#include "impctl/sim/initial_scenario.hpp"

namespace impctl::yaml {

struct InitialScenarioOptions {
  std::string model;        ///< a .urdf or an .xml, as robot.model will name it (relative to the working directory)
  std::string tip;          ///< URDF: the end-effector link
  std::string site;         ///< MJCF: the end-effector site
  /// the MuJoCo plant's MJCF of a URDF's arm; empty: the .xml of the same name beside the URDF,
  /// if there is one with a site named as the tip; "none": no MuJoCo plant
  std::string mjcf;
  std::string mjcf_site;    ///< its site (default: the tip's name)
  InitialScenarioRequest request;  ///< robot and poses are filled from the model
};

struct InitialScenarioFile {
  std::string text;          ///< the scenario, commented
  InitialScenario scenario;  ///< what was chosen
  std::string model, tip, site, mjcf, mjcf_site;  ///< as written into it (mjcf empty: no MuJoCo plant)
  std::vector<std::string> notes;  ///< what the robot files' reading left out (mjcf_compat.hpp)
};

/// Errors name the command line's options (prefix + "tip", "wall-distance", ...).
std::optional<InitialScenarioFile> initial_scenario_file(const InitialScenarioOptions& options, ParamErrors& errors,
                                                         const std::string& prefix = "--");

}  // namespace impctl::yaml
