#pragma once
// The paper's printed 1-D numbers (Eqs. 11-15, 24, Table 1, the claims of Fig. 2 and Sec. 4.3)
// beside impctl's: the rows of `impctl paper` and their JSON (schema impctl.paper/1).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace impctl::io {

struct PaperRow {
  std::string source;    ///< "Eq. 14"
  std::string quantity;  ///< "lambda_DB-IC [1/s]"
  std::string paper;     ///< as printed ("-" where the paper prints nothing)
  std::string impctl;    ///< computed
  bool agrees = false;   ///< impctl's value rounds to the printed digits
  std::string note;
};

std::vector<PaperRow> paper_rows();
nlohmann::json paper_json();

}  // namespace impctl::io
