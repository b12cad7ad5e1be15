#pragma once
// impctl tune's text: its option parsing and the table's cells, shared by the 1-D config's
// tuning (tune_command.cpp) and a scenario's (tune_scenario.cpp).

#include <string>
#include <vector>

#include "impctl/analysis1d/arm_tuning.hpp"
#include "impctl/analysis1d/robust_box.hpp"
#include "impctl/analysis1d/tuner.hpp"
#include "impctl/param_error.hpp"
#include "commands.hpp"

namespace impctl::app::tune_text {

/// "NAME=A:B" -> NAME, A, B; errors name `flag`
bool parse_range(const std::string& text, const std::string& flag, std::string& name, double& lo, double& hi,
                 ParamErrors& errors);
std::string sci(double v);                                  ///< 4 significant digits
std::string pad(const std::string& s, std::size_t width);   ///< left-aligned in `width`, at least one space after
std::string short_number(double v);                         ///< 6 significant digits
std::string range_text(const analysis1d::ErrorRange& r);    ///< "[a, b]"
std::string proof_text(const analysis1d::Design& d);        ///< the proof, or why there is none
std::string design_csv_row(const analysis1d::Design& d);    ///< method,found,p_gain,d_gain,integration_step,accuracy,box_factor
/// the designs' table: method, robust, P, D, Delta t, accuracy, box factor, proof
std::string design_table(const std::vector<analysis1d::Design>& designs);
/// --uncertainty's ranges into `box`; true if eps_M was given. For a scenario (`scenario`) only
/// eps_M has a counterpart.
bool parse_uncertainty(const std::vector<std::string>& texts, bool scenario, analysis1d::UncertaintyBox& box,
                       ParamErrors& errors);
/// --pareto-max too large for `box` (analysis1d::pareto_limit): an error, `whose` the box's ("eps_M's")
void check_pareto_box(const TuneOptions& o, const analysis1d::UncertaintyBox& box, const std::string& whose,
                      ParamErrors& errors);
/// --range, --accuracy, --grid into `s`; --method's methods
std::vector<Method> search_options(const TuneOptions& o, analysis1d::TuneSettings& s, ParamErrors& errors);

}  // namespace impctl::app::tune_text
