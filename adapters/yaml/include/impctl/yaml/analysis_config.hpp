#pragma once
// Loading the 1-D analysis configuration (configs/paper-1d.yaml) from YAML, with overrides.
//
// A plant or impedance section gives either the physical form (mass, damping, stiffness) or the
// second-order form of Eq. 7 (zeta, omega, gain), not both. Every problem is reported at once.

#include <string>
#include <string_view>
#include <vector>

#include "impctl/analysis1d/analysis.hpp"
#include "impctl/yaml/field_info.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml {


/// Every key of the 1-D analysis configuration.
const std::vector<FieldInfo>& analysis_fields();

struct LoadResult {
  analysis1d::AnalysisConfig config;
  ParamErrors errors;  ///< empty when config is valid
  /// legal but likely unstable in discrete time (impctl/sampling.hpp); only when errors is empty
  ParamErrors warnings;
  bool ok() const { return errors.empty(); }
};

/// A parsed configuration document, to which different overrides can be applied (sweeps).
class AnalysisConfigSource {
 public:
  /// The built-in default: the paper's example of Sec. 3.5.
  static AnalysisConfigSource builtin();
  /// Parse a file. Problems (missing file, syntax) show up in load().
  static AnalysisConfigSource from_file(const std::string& path);
  static AnalysisConfigSource from_string(std::string_view yaml_text, std::string origin = "<string>");

  /// The validated configuration with `overrides` applied in order.
  LoadResult load(const std::vector<Override>& overrides = {}) const;

 private:
  std::string text_;
  std::string origin_;
  ParamErrors source_errors_;
};

/// A key that --sweep accepts: eps_M, eps_B, eps_K (via errors.*) or any numeric config key.
bool sweepable(const std::string& key);

/// The configuration at each value of a sweep (`overrides`, then spec.key = value), every value
/// loaded and validated; the problems of all values go to `errors`, each tagged with its value.
std::vector<std::pair<double, analysis1d::AnalysisConfig>> load_sweep(const AnalysisConfigSource& source,
                                                                       const std::vector<Override>& overrides,
                                                                       const SweepSpec& spec, ParamErrors& errors);

/// A configuration as YAML text, in the layout of configs/paper-1d.yaml (physical form).
std::string to_yaml(const analysis1d::AnalysisConfig& config);

}  // namespace impctl::yaml
