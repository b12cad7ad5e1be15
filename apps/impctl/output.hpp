#pragma once
// The app's exit statuses and error printing; the documents themselves are in impctl::io.

#include "impctl/json/analysis_json.hpp"
#include "impctl/json/paper_json.hpp"
#include "impctl/param_error.hpp"

#include <string>
#include <vector>

namespace impctl::app {

using namespace impctl::io;

/// Exit statuses of the app.
inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
/// an output (a file named on the command line, or stdout) could not be written completely;
/// nothing partial is left under the requested name
inline constexpr int kExitWriteFailed = 3;

/// Prints "impctl: error: <message>" for each error to stderr; returns kExitBadInput.
int report_errors(const ParamErrors& errors);

/// Prints "impctl: error: <field> = '<path>': <why>" to stderr; returns kExitWriteFailed.
int report_write_failure(const std::string& field, const std::string& path, const std::string& why);

/// Prints "impctl: warning: <message>" for each warning to stderr (the run goes on).
void report_warnings(const ParamErrors& warnings);

/// "a,b,c" as numbers; each bad entry named `field`[i]
std::vector<double> parse_list(const std::string& text, const std::string& field, ParamErrors& errors);

}  // namespace impctl::app
