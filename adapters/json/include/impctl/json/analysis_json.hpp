#pragma once
// The JSON documents of impctl (schemas impctl.analyze/1, impctl.paper/1, impctl.simulate/2),
// shared by the command line and the Python package so that both give the same values; plus
// the number formatting and atomic file writes they use.

#include <complex>
#include <nlohmann/json.hpp>
#include <string>

#include "impctl/analysis1d/analysis.hpp"
#include "impctl/sim/simulation.hpp"
#include "impctl/param_error.hpp"

namespace impctl::io {

/// Fixed-point text with `decimals` digits; "nan", "inf" for non-finite values.
std::string fixed(double value, int decimals);

/// "-5.833 ± 9.091i" for a complex pair, "-2.000, -7.000" for a real pair.
std::string pair_text(const std::complex<double>& first, const std::complex<double>& second, int decimals);

nlohmann::json complex_json(const std::complex<double>& z);
nlohmann::json to_json(const analysis1d::EigenPair& pair);
nlohmann::json to_json(const analysis1d::StableInterval& interval);
nlohmann::json to_json(const analysis1d::AnalysisConfig& config);
nlohmann::json to_json(const analysis1d::AnalysisReport& report, const analysis1d::AnalysisConfig& config);

/// impctl.simulate/2 metrics of one run
nlohmann::json to_json(const RunMetrics& metrics);

/// {"version", "commit"} of this build
nlohmann::json version_json();

}  // namespace impctl::io
