#pragma once
// A file of the repository as text, and a shipped config as text with its models/ paths made
// absolute (the configs name them relative to the repository, the tests run elsewhere).

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace impctl::test {

inline std::string source_text(const std::string& relative) {
  std::ifstream in(std::string(IMPCTL_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string config_text(const std::string& relative) {
  std::string text = source_text(relative);
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"model: models/", std::string("model: ") + IMPCTL_SOURCE_DIR + "/models/"},
                                 {"base: ", std::string("base: ") + IMPCTL_SOURCE_DIR + "/configs/"}}) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  }
  return text;
}

/// `text` over the paper's nominal scenario (configs/paper-2d-nominal.yaml as its base)
inline std::string on_paper_nominal(const std::string& text) {
  return std::string("base: ") + IMPCTL_SOURCE_DIR + "/configs/paper-2d-nominal.yaml\n" + text;
}

}  // namespace impctl::test
