#pragma once
// A contact scenario as a 1-D tuning problem (docs/tuning.md, "On a contact scenario"): the loop
// along the wall's normal u, tuned in sampled data at the scenario's own control period, and
// the designs validated by running the scenario over the box.
//
//   plant      M_p = the arm's apparent mass along u, 1 / (u^T J_v H^-1 J_v^T u), over the
//              nominal DB-IC run (the geometric mean of every sample's); B_p = K_p = 0 (the
//              arm's joints have no damping or stiffness)
//   impedance  M_m = u^T M u, B_m = u^T B u, K_m = u^T K u (translation, in W)
//   sampling   T = simulation.control_period, d = simulation.computation_delay, zero-order hold
//
// The arm's laws use the model's H(q) (Eqs. 3, 5, 20), so its variation along the task is not an
// error for them; what is, is the model's own: controller_model.inertia_scale = 1 + eps_M makes
// Lambda_believed = (1 + eps_M) Lambda on every axis at every pose (scaled_dynamics.hpp).
//
// The loading and the runs are the YAML adapter's (impctl/yaml/scenario_tuning.hpp); this
// header is the problem and the result, plain values.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "impctl/analysis1d/arm_tuning.hpp"

namespace impctl::analysis1d {

/// A scenario's loop along its wall's normal (above).
struct NormalProblem {
  std::string scenario;  ///< its file
  std::string arm;       ///< its true arm: the model file, or the planar arm's closed forms
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< the wall's, in W
  double impedance_mass = 0.0, impedance_damping = 0.0, impedance_stiffness = 0.0;  ///< u^T M u, ...
  ApparentMassRange mass;  ///< along u over the nominal DB-IC run's control samples
  double period = 0.0;     ///< simulation.control_period [s]
  int delay = 0;           ///< simulation.computation_delay [samples]
  IntegrationScheme pb_scheme = IntegrationScheme::kExact, im_scheme = IntegrationScheme::kExact;
};

/// The 1-D parameters of the problem: plant (M_p, 0, 0), the impedance along u, IM-IC's
/// predictor the scenario's, no configured error (the paper's example for the rest).
Params normal_params(const NormalProblem& problem);

/// The search's settings for the problem: `search`'s ranges, grid and criterion, the box eps_M
/// only, stability in sampled data at the scenario's period and delay, every |z| < max_radius.
TuneSettings normal_settings(const NormalProblem& problem, const ErrorRange& eps_m, const TuneSettings& search,
                             double max_radius);

/// The designs as the scenario's keys, in order: pb.p_gain, pb.d_gain, im.p_gain, im.d_gain,
/// im.integration_step for the designs found (P I and D I in joint space, per unit inertia,
/// Eqs. 5 and 20: the same loop on every task axis); values as text, to be --set.
std::vector<std::pair<std::string, std::string>> design_keys(const std::vector<Design>& designs);

/// How one method fared over the validation's runs.
struct ValidationVerdict {
  Method method = Method::kDynamicsBased;
  int runs = 0, stable = 0;
  int passed = 0;           ///< stable, and in contact where the ideal model is (contact_tolerance)
  int most_losses = 0;      ///< the most contact losses of a stable run
  int model_losses = 0;     ///< the ideal model's most
  double worst_miss = 0.0;  ///< time out of the model's contact over the model's contact time
  double worst_rms = 0.0;   ///< rms_impedance_error [m]
  double worst_peak_force = 0.0;  ///< [N]
  std::string first_failure;      ///< "inertia_scale 0.7: ..."; empty when none failed
};

/// The scenario with the designs' keys run at `points` values of controller_model.inertia_scale
/// over 1 + the box's eps_M, every method; and at the nominal (1) with the scenario's own gains
/// and with the designs'.
struct ContactValidation {
  int points = 0;
  double scale_lower = 1.0, scale_upper = 1.0;
  double contact_tolerance = 0.01;
  bool complete = true;        ///< false: stopped before every point was run
  std::string sweep_command;   ///< the impctl sweep that gives the same rows
  std::vector<ValidationVerdict> methods;  ///< DB-IC, PB-IC, IM-IC
  /// per method, rms_impedance_error [m] at the nominal with the scenario's gains and with the
  /// designs' (NaN: the run was not ok)
  std::vector<double> nominal_configured, nominal_tuned;
};

struct ContactTuning {
  NormalProblem problem;
  Params params;          ///< normal_params(problem)
  TuneSettings settings;  ///< normal_settings(...)
  std::vector<Design> designs;
  std::vector<std::pair<std::string, std::string>> keys;  ///< design_keys(designs)
  std::optional<ContactValidation> validation;
};

}  // namespace impctl::analysis1d
