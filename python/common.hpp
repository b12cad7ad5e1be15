#pragma once
// What the two translation units of impctl._impctl share (bindings.cpp: whole runs and documents;
// blocks.cpp: the building blocks): the errors as the command line prints them, the overrides, and
// a scenario's source.

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/yaml/overrides.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace impctl::python {

/// The Python exception _impctl.ConfigError (impctl.ConfigError): its text is the lines the
/// command line prints, each "impctl: error: FIELD = VALUE: CONSTRAINT".
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const ParamErrors& errors) {
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "\n") + std::string("impctl: error: ") + e.message();
  throw ConfigError(text);
}

/// legal but likely unstable in discrete time: Python's RuntimeWarning, the CLI's stderr line
inline void warn(const ParamErrors& warnings) {
  for (const auto& w : warnings) {
    const std::string text = "impctl: warning: " + w.message();
    if (PyErr_WarnEx(PyExc_RuntimeWarning, text.c_str(), 1) != 0) throw pybind11::error_already_set();
  }
}

inline std::vector<yaml::Override> overrides_of(const std::vector<std::string>& sets, ParamErrors& errors) {
  std::vector<yaml::Override> out;
  for (const auto& s : sets) {
    if (auto o = yaml::parse_override(s, "--set", errors)) out.push_back(*o);
  }
  return out;
}

/// a path, or (when `is_text`) the YAML/JSON text of a scenario
inline yaml::ScenarioSource scenario_source(const std::string& scenario, bool is_text) {
  return is_text ? yaml::ScenarioSource::from_string(scenario, "<python scenario>")
                 : yaml::ScenarioSource::from_file(scenario);
}

/// the building blocks' classes (blocks.cpp)
void bind_blocks(pybind11::module_& m);

}  // namespace impctl::python
