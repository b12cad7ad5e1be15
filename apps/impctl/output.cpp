#include "output.hpp"

#include <iostream>

namespace impctl::app {

int report_errors(const ParamErrors& errors) {
  for (const auto& e : errors) std::cerr << "impctl: error: " << e.message() << "\n";
  return kExitBadInput;
}

void report_warnings(const ParamErrors& warnings) {
  for (const auto& w : warnings) std::cerr << "impctl: warning: " << w.message() << "\n";
}

}  // namespace impctl::app
