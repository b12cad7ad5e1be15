#pragma once
// What the two translation units of impctl._impctl share (bindings.cpp: whole runs and documents;
// blocks.cpp: the building blocks): the errors as the command line prints them, the overrides, and
// a scenario's source.

#include <pybind11/pybind11.h>

#include <atomic>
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

/// a path, or (when `is_text`) the YAML/JSON text of a scenario; no text: the paper's nominal
/// scenario (the package's None)
inline yaml::ScenarioSource scenario_source(const std::string& scenario, bool is_text) {
  if (is_text && scenario.empty()) return yaml::ScenarioSource::paper_nominal();
  return is_text ? yaml::ScenarioSource::from_string(scenario, "<python scenario>")
                 : yaml::ScenarioSource::from_file(scenario);
}

/// One object serves one thread at a time. The building blocks that hold state (RobotModel's
/// terms, a Controller's data, a Plant, an IdealImpedance, Metrics) release the GIL while C++
/// computes, so two Python threads could be inside one object at once; each of their methods
/// holds an InUse for its whole call instead, and a second caller meanwhile gets RuntimeError
/// "impctl.<Class>: in use by another thread" (no wait, no lock taken: a shared object is a bug
/// to be told, and one object per thread is the fix). Sequential use from several threads is fine.
/// The flag an object's InUse sets; a moved-to object (pybind11 moves a new one into place) starts free.
struct Busy {
  std::atomic<bool> flag{false};
  Busy() = default;
  Busy(Busy&&) noexcept {}
  Busy& operator=(Busy&&) noexcept { return *this; }
};

class InUse {
 public:
  InUse(Busy& busy, const char* object) : busy_(busy.flag) {
    if (busy_.exchange(true, std::memory_order_acquire)) {
      throw std::runtime_error(std::string("impctl.") + object +
                               ": in use by another thread; an object serves one thread at a time (make one per thread)");
    }
  }
  ~InUse() { busy_.store(false, std::memory_order_release); }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  std::atomic<bool>& busy_;
};

/// the building blocks' classes (blocks.cpp)
void bind_blocks(pybind11::module_& m);

}  // namespace impctl::python
