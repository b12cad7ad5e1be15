#pragma once
// impctl tune --scenario: a contact scenario as a tuning problem (yaml/scenario_tuning.hpp), its
// options checked and its result printed (tune_scenario.cpp).

#include "commands.hpp"

namespace impctl::app {

int run_tune_scenario(const TuneOptions& options);

}  // namespace impctl::app
