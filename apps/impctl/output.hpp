#pragma once
// Output helpers of the impctl app: number formatting, JSON conversion, atomic file writes.

#include <complex>
#include <nlohmann/json.hpp>
#include <string>

#include "impctl/analysis1d/analysis.hpp"
#include "impctl/param_error.hpp"

namespace impctl::app {

/// Exit statuses of the app.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

/// Prints "impctl: error: <message>" for each error to stderr; returns kExitBadInput.
int report_errors(const ParamErrors& errors);

/// Fixed-point text with `decimals` digits; "nan", "inf" for non-finite values.
std::string fixed(double value, int decimals);

/// "-5.833 ± 9.091i" for a complex pair, "-2.000, -7.000" for a real pair.
std::string pair_text(const std::complex<double>& first, const std::complex<double>& second, int decimals);

nlohmann::json complex_json(const std::complex<double>& z);
nlohmann::json to_json(const analysis1d::EigenPair& pair);
nlohmann::json to_json(const analysis1d::StableInterval& interval);
nlohmann::json to_json(const analysis1d::AnalysisConfig& config);
nlohmann::json to_json(const analysis1d::AnalysisReport& report, const analysis1d::AnalysisConfig& config);

/// Writes `content` to `path` through a temporary file in the same directory and a rename, so
/// that the file is either complete or untouched. Returns an error message, or "" on success.
std::string write_file_atomically(const std::string& path, const std::string& content);

}  // namespace impctl::app
