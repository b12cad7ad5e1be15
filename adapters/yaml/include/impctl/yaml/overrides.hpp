#pragma once
// Command-line overrides of single config values: "--set impedance.damping=400".

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "impctl/param_error.hpp"

namespace impctl::yaml {

struct Override {
  std::string key;    ///< dotted key, e.g. "impedance.damping"
  std::string value;  ///< YAML text of the value, e.g. "400" or "[-2, 2]"
};

/// Splits "key=value". On a malformed text, appends an error naming `flag` and returns nullopt.
std::optional<Override> parse_override(std::string_view text, std::string_view flag, ParamErrors& errors);

/// A sweep over one numeric key: "eps_B=-0.8:0.8:161" (eps_M, eps_B, eps_K are short for
/// errors.eps_M, ...). count >= 1 values from start to stop, both included.
struct SweepSpec {
  std::string name;  ///< as the user wrote it (the CSV column)
  std::string key;   ///< the config key it sets
  double start = 0.0;
  double stop = 0.0;
  int count = 0;
};

/// `flag` names the option in an error (--sweep, --grid).
std::optional<SweepSpec> parse_sweep(std::string_view text, ParamErrors& errors, std::string_view flag = "--sweep");

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `name`, if it is close enough to be a likely typo.
std::optional<std::string> nearest(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace impctl::yaml
