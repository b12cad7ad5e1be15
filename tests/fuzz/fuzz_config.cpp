// libFuzzer target: the YAML loaders (the 1-D analysis configuration when the first byte is
// even, the planar scenario when odd) on arbitrary text, with lines "@set KEY=VALUE" taken as
// --set overrides. Checked: nothing throws; an accepted configuration validates, prints with
// to_yaml and reads back to the same text; every rejection names a field and a constraint.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_config.hpp"

namespace {

using namespace impctl;

[[noreturn]] void violated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "impctl fuzz: invariant violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void check_errors(const ParamErrors& errors) {
  for (const auto& e : errors) {
    if (e.field.empty() || e.constraint.empty()) violated("an error without its field or constraint", e.message());
  }
}

template <class Load, class Reload, class Print>
void round_trip(const Load& loaded, const Reload& reload, const Print& print) {
  check_errors(loaded.errors);
  if (!loaded.ok()) return;
  const std::string text = print(loaded);
  const auto again = reload(text);
  if (!again.ok()) violated("to_yaml of an accepted configuration is rejected", text + "\n" + again.errors.front().message());
  if (print(again) != text) violated("to_yaml does not read back to itself", text + "\n---\n" + print(again));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 16384) return 0;
  const bool scenario = (data[0] & 1) != 0;
  std::string document;
  std::vector<yaml::Override> overrides;
  ParamErrors override_errors;
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("@set ", 0) == 0) {
      if (auto o = yaml::parse_override(line.substr(5), "--set", override_errors)) overrides.push_back(*o);
    } else {
      document += line + "\n";
    }
  }
  check_errors(override_errors);
  try {
    if (scenario) {
      const auto loaded = yaml::ScenarioSource::from_string(document, "fuzz").load(overrides);
      if (loaded.ok() && !loaded.scenario.validate().empty()) violated("accepted but invalid", document);
      round_trip(
          loaded, [](const std::string& t) { return yaml::ScenarioSource::from_string(t).load(); },
          [](const yaml::ScenarioLoadResult& r) { return yaml::to_yaml(r.scenario); });
    } else {
      const auto loaded = yaml::AnalysisConfigSource::from_string(document, "fuzz").load(overrides);
      if (loaded.ok() && !analysis1d::validate(loaded.config).empty()) violated("accepted but invalid", document);
      round_trip(
          loaded, [](const std::string& t) { return yaml::AnalysisConfigSource::from_string(t).load(); },
          [](const yaml::LoadResult& r) { return yaml::to_yaml(r.config); });
    }
  } catch (const std::exception& e) {
    violated("the loader threw", e.what());
  }
  return 0;
}
