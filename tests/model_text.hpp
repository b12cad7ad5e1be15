#pragma once
// Editing a robot model file's text in a test (a variant of a shipped model): plain string
// replacement, since GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizers.

#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace impctl::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// every occurrence of `from` replaced by `to`; at least one must exist
inline std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not in the model's text: " << from;
  while (at != std::string::npos) {
    text.replace(at, from.size(), to);
    at = text.find(from, at + to.size());
  }
  return text;
}

/// each attribute value `name="..."` replaced by what `edit` makes of it
template <typename Edit>
std::string edit_attribute(std::string text, const std::string& name, Edit edit) {
  const std::string open = name + "=\"";
  std::size_t at = text.find(open);
  EXPECT_NE(at, std::string::npos) << "no attribute " << name;
  while (at != std::string::npos) {
    const std::size_t begin = at + open.size();
    const std::size_t end = text.find('"', begin);
    const std::string value = edit(text.substr(begin, end - begin));
    text.replace(begin, end - begin, value);
    at = text.find(open, begin + value.size());
  }
  return text;
}

/// the text written to the test's temporary directory; returns its path
/// `text` in a file of the test's own (CTest runs tests in parallel processes: a shared name in
/// the temporary directory let one test read another's half-written file). A directory per
/// process keeps the file name, which MJCF and URDF messages show.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string dir = testing::TempDir() + "/impctl-test-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace impctl::test
