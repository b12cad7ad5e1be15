#pragma once
// impctl tune --scenario (and --along): a contact scenario as a tuning problem (tune_scenario.cpp).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "commands.hpp"
#include "impctl/numeric/discretize.hpp"
#include "impctl/sim/planar_scenario.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::app {

/// A scenario, its wall's normal u, the impedance along u, and the true arm's configurations
/// along the task (the nominal DB-IC run's, every control sample) with its apparent mass along u.
struct TuningScenario {
  std::string path;
  bool robot = false;           ///< a robot scenario (arm), else the planar one
  PlanarScenario planar;
  RobotScenario arm;
  std::string arm_name;
  std::shared_ptr<const RobotModel> plant;  ///< the true arm, with its tool
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< the wall's, in W
  double impedance_mass = 0.0, impedance_damping = 0.0, impedance_stiffness = 0.0;  ///< u^T M u, ...
  double period = 0.0;
  int delay = 0;
  IntegrationScheme pb_scheme = IntegrationScheme::kExact, im_scheme = IntegrationScheme::kExact;
  long configurations = 0;      ///< the run's samples where the arm can move along u
  std::vector<JointVector> q;   ///< those configurations, every stride-th: at most kMaxConfigurations
  double mass_min = 0.0, mass_max = 0.0, mass_nominal = 0.0;  ///< 1 / (u^T J_v H^-1 J_v^T u) [kg]
  RunMetrics nominal;           ///< the nominal DB-IC run's
};

/// The configurations a TuningScenario keeps (--along's --samples at most this): 1e5 of 12
/// joints is 10 MB, whatever the run's duration.
inline constexpr long kMaxConfigurations = 100000;

/// Loads `path` with `overrides` and runs it once (DB-IC); false with errors naming the field.
bool load_tuning_scenario(const std::string& path, const std::vector<yaml::Override>& overrides, TuningScenario& t,
                          ParamErrors& errors);

int run_tune_scenario(const TuneOptions& options);

}  // namespace impctl::app
