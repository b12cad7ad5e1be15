#pragma once
// A file of the repository as text, and a shipped config as text with its models/ paths made
// absolute (the configs name them relative to the repository, the tests run elsewhere).

#include <fstream>
#include <sstream>
#include <string>

namespace impctl::test {

inline std::string source_text(const std::string& relative) {
  std::ifstream in(std::string(IMPCTL_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string config_text(const std::string& relative) {
  std::string text = source_text(relative);
  const std::string from = "model: models/", to = std::string("model: ") + IMPCTL_SOURCE_DIR + "/models/";
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

}  // namespace impctl::test
