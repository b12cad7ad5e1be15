#include "impctl/robot/model_file.hpp"

#include <filesystem>
#include <fstream>

namespace impctl {

std::optional<std::string> read_model_file(const std::string& path, const std::string& field, ParamErrors& errors) {
  // a regular file only: a device or a pipe (/dev/zero, /dev/stdin, a FIFO) may never end or
  // never answer, and MuJoCo opens the file again itself
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    ParamChecker(errors).fail(field, path, "must be a regular file (not a device, a pipe or a folder)");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ParamChecker(errors).fail(field, path, "must be a readable file");
    return std::nullopt;
  }
  // one byte past the limit is enough to know (a device such as /dev/zero never ends)
  std::string text(kMaxModelFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxModelFileBytes) {
    ParamChecker(errors).fail(field, path,
                              "must be at most " + std::to_string(kMaxModelFileBytes) + " bytes (a model file's size limit)");
    return std::nullopt;
  }
  return text;
}

int count_xml_elements(std::string_view text, std::string_view tag) {
  int count = 0;
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at + 1)) {
    if (text.compare(at + 1, tag.size(), tag) != 0) continue;
    const std::size_t after = at + 1 + tag.size();
    if (after >= text.size()) break;
    const char c = text[after];
    if (c == ' ' || c == '>' || c == '/' || c == '\t' || c == '\n' || c == '\r') ++count;
  }
  return count;
}

}  // namespace impctl
