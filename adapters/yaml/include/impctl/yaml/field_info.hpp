#pragma once
// One configurable value of a YAML configuration: the schema row that the loaders, the --set
// overrides, the Python API, `impctl parameters` (docs/parameters.md) and the schema tests share.

#include <string>

namespace impctl::yaml {

struct FieldInfo {
  std::string key;          ///< dotted: section.name
  std::string unit;         ///< SI, empty for dimensionless
  std::string description;
  bool required = false;
  /// number, integer, boolean, [a, b], a 2x2 matrix, a per-joint number or pair, or "one of ..."
  std::string type = "number";
  /// the accepted values beyond the type: "> 0", ">= 0", "> -1", "[0, 1]", "(0, 0.5)", "[2, 1e6]"
  /// (intervals, checked by the schema tests), or a sentence ("symmetric, positive definite");
  /// empty: any finite value
  std::string bounds;
};

}  // namespace impctl::yaml
