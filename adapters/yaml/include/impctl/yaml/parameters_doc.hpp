#pragma once
// docs/parameters.md, generated from the schema (analysis_fields(), scenario_fields()): every
// configurable value with its type, unit, default, bounds and meaning. `impctl parameters`
// prints it; a test keeps the committed file equal to it.

#include <string>

namespace impctl::yaml {

std::string parameters_markdown();

}  // namespace impctl::yaml
