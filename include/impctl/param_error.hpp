#pragma once
// A problem with one user-supplied value: which field, what value, what was expected.
//
// Validation in impctl never stops at the first problem: validators return every
// ParamError at once, so that a user fixes a config in one pass.

#include <string>
#include <string_view>
#include <vector>

namespace impctl {

struct ParamError {
  std::string field;       ///< dotted config key, e.g. "plant.mass"
  std::string value;       ///< the offending value as text, e.g. "-1"
  std::string constraint;  ///< what was expected, e.g. "must be > 0 [kg]"

  /// "plant.mass = -1: must be > 0 [kg]"
  std::string message() const;
};

using ParamErrors = std::vector<ParamError>;

/// Shortest text that reads back to the same double ("0.1", "1e+300", "nan", "inf").
std::string format_number(double value);

/// Collects ParamErrors for scalar checks. Each check returns whether the value passed.
class ParamChecker {
 public:
  explicit ParamChecker(ParamErrors& errors) : errors_(errors) {}

  bool finite(std::string_view field, double value, std::string_view unit = {});
  bool positive(std::string_view field, double value, std::string_view unit = {});
  bool nonnegative(std::string_view field, double value, std::string_view unit = {});
  /// value > bound (strict), and finite.
  bool greater_than(std::string_view field, double value, double bound, std::string_view unit = {});
  /// An error with a free-form constraint text.
  void fail(std::string_view field, std::string value, std::string constraint);

 private:
  ParamErrors& errors_;
};

}  // namespace impctl
