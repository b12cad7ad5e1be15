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
  /// the accepted values beyond the type, each form one that tests/test_schema.cpp turns into
  /// values that must be rejected: "finite"; an interval "> 0", ">= 0", "> -1", "[0, 1]",
  /// "(0, 0.5)", "[2, 1e6]" (optionally followed by ", " and a cross-field sentence it knows);
  /// "symmetric, positive definite" or "symmetric, positive semi-definite" (matrices); "a unit
  /// vector"; "lower < upper"; "not all zero"; "below guard.joint_max", "above guard.joint_min".
  /// Empty only for booleans and enumerations, whose type is the whole constraint.
  std::string bounds;
};

}  // namespace impctl::yaml
