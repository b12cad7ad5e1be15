#include "output.hpp"

#include <iostream>

namespace impctl::app {

int report_errors(const ParamErrors& errors) {
  for (const auto& e : errors) std::cerr << "impctl: error: " << e.message() << "\n";
  return kExitBadInput;
}

}  // namespace impctl::app
