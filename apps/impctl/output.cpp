#include "output.hpp"

#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace impctl::app {

int report_errors(const ParamErrors& errors) {
  for (const auto& e : errors) std::cerr << "impctl: error: " << e.message() << "\n";
  return kExitBadInput;
}

int report_write_failure(const std::string& field, const std::string& path, const std::string& why) {
  std::cerr << "impctl: error: " << field << " = '" << path << "': " << why << "\n";
  return kExitWriteFailed;
}

void report_warnings(const ParamErrors& warnings) {
  for (const auto& w : warnings) std::cerr << "impctl: warning: " << w.message() << "\n";
}


/// "a,b,c" as numbers; each bad entry named `field`[i]
std::vector<double> parse_list(const std::string& text, const std::string& field, ParamErrors& errors) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      errors.push_back({field + "[" + std::to_string(out.size() + 1) + "]", item, "must be a finite number (entries numbered from 1)"});
      out.push_back(0.0);
    }
  }
  return out;
}

}  // namespace impctl::app
