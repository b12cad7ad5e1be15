#include "impctl/json/simulate_json.hpp"

#include <stdexcept>

#include "impctl/json/analysis_json.hpp"

namespace impctl::io {

nlohmann::json simulate_json(const std::string& scenario_file, const std::string& scenario_yaml,
                             const nlohmann::json& context, const std::vector<std::pair<Method, SimulationResult>>& runs,
                             const std::string& plant) {
  nlohmann::json out_runs = nlohmann::json::array();
  for (const auto& [m, r] : runs) {
    out_runs.push_back({{"method", std::string(method_name(m))},
                        {"key", std::string(method_key(m))},
                        {"samples", r.sample_count},
                        {"plant", plant},
                        {"metrics", to_json(r.metrics)}});
  }
  nlohmann::json doc = {{"impctl", version_json()},
                        {"schema", "impctl.simulate/2"},
                        {"scenario_file", scenario_file},
                        {"scenario_yaml", scenario_yaml},
                        {"runs", out_runs}};
  for (const auto& [key, value] : context.items()) {
    if (doc.contains(key)) throw std::invalid_argument("simulate_json: context key '" + key + "' is the document's own");
    doc[key] = value;
  }
  return doc;
}

}  // namespace impctl::io
