#include "impctl/param_error.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace impctl {

std::string ParamError::message() const { return field + " = " + value + ": " + constraint; }

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

namespace {
std::string with_unit(std::string text, std::string_view unit) {
  if (!unit.empty()) {
    text += " [";
    text += unit;
    text += "]";
  }
  return text;
}
}  // namespace

void ParamChecker::fail(std::string_view field, std::string value, std::string constraint) {
  errors_.push_back(ParamError{std::string(field), std::move(value), std::move(constraint)});
}

bool ParamChecker::finite(std::string_view field, double value, std::string_view unit) {
  if (std::isfinite(value)) return true;
  fail(field, format_number(value), with_unit("must be a finite number", unit));
  return false;
}

bool ParamChecker::positive(std::string_view field, double value, std::string_view unit) {
  if (std::isfinite(value) && value > 0.0) return true;
  fail(field, format_number(value), with_unit("must be a finite number > 0", unit));
  return false;
}

bool ParamChecker::nonnegative(std::string_view field, double value, std::string_view unit) {
  if (std::isfinite(value) && value >= 0.0) return true;
  fail(field, format_number(value), with_unit("must be a finite number >= 0", unit));
  return false;
}

bool ParamChecker::greater_than(std::string_view field, double value, double bound, std::string_view unit) {
  if (std::isfinite(value) && value > bound) return true;
  fail(field, format_number(value), with_unit("must be a finite number > " + format_number(bound), unit));
  return false;
}

}  // namespace impctl
