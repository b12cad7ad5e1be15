// impctl paper: every number the paper prints for its 1-D example (Sec. 3.5, 4.3), beside
// what impctl computes from the control laws, and whether the two agree to the printed digits.

#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "impctl/version.hpp"
#include "output.hpp"

namespace impctl::app {

int run_paper(const PaperOptions& o) {
  if (o.json) {
    std::cout << paper_json().dump(2) << "\n";
    return kExitOk;
  }
  const std::vector<PaperRow> table = paper_rows();
  std::cout << "impctl " << kVersion << " (" << kGitCommit
            << "): the paper's printed 1-D numbers (Sec. 3.5, 4.3) beside impctl's\n";
  std::cout << "agrees: impctl's value rounds to the printed digits\n\n";
  char line[512];
  std::snprintf(line, sizeof(line), "%-8s %-28s %-16s %-26s %-7s %s\n", "source", "quantity", "paper", "impctl", "agrees",
                "note");
  std::cout << line;
  for (const auto& r : table) {
    const char* verdict = r.paper == "-" ? "-" : (r.agrees ? "yes" : "NO");
    // the ± sign takes two bytes for one column
    const int extra_paper = r.paper.find("±") != std::string::npos ? 1 : 0;
    const int extra_mine = r.impctl.find("±") != std::string::npos ? 1 : 0;
    std::snprintf(line, sizeof(line), "%-8s %-28s %-*s %-*s %-7s %s\n", r.source.c_str(), r.quantity.c_str(),
                  16 + extra_paper, r.paper.c_str(), 26 + extra_mine, r.impctl.c_str(), verdict, r.note.c_str());
    std::cout << line;
  }
  return kExitOk;
}

}  // namespace impctl::app
