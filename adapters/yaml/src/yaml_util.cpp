#include "yaml_util.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace impctl::yaml::detail {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "(empty)";
  if (node.IsScalar()) return node.Scalar();
  std::string text = node.IsMap() ? "{" : "[";
  bool first = true;
  for (const auto& item : node) {
    if (!first) text += ", ";
    first = false;
    text += node.IsMap() ? describe(item.first) : describe(item);
  }
  return text + (node.IsMap() ? "}" : "]");
}

bool scalar_to_double(const std::string& text, double& value) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  static const std::pair<const char*, double> specials[] = {
      {".nan", kNaN}, {".NaN", kNaN}, {".NAN", kNaN},   {".inf", kInf},   {".Inf", kInf},
      {".INF", kInf}, {"+.inf", kInf}, {"-.inf", -kInf}, {"-.Inf", -kInf}, {"-.INF", -kInf}};
  for (const auto& [name, v] : specials) {
    if (text == name) {
      value = v;
      return true;
    }
  }
  std::string_view s = text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

namespace {

// depth-first over the node graph, following aliases (an alias is the same node object, met
// again): `budget` falls by one per node met, and the walk stops when it runs out
bool within_limits(const YAML::Node& node, int depth, long& budget, int& deepest) {
  if (--budget < 0) return false;
  deepest = std::max(deepest, depth);
  if (depth > kMaxConfigDepth) return false;
  if (node.IsSequence()) {
    for (const auto& item : node) {
      if (!within_limits(item, depth + 1, budget, deepest)) return false;
    }
  } else if (node.IsMap()) {
    for (const auto& item : node) {
      if (!within_limits(item.first, depth + 1, budget, deepest)) return false;
      if (!within_limits(item.second, depth + 1, budget, deepest)) return false;
    }
  }
  return true;
}

}  // namespace

std::string check_config_size(const YAML::Node& root) {
  long budget = kMaxConfigNodes;
  int deepest = 0;
  if (within_limits(root, 0, budget, deepest)) return "";
  if (deepest > kMaxConfigDepth) {
    return "must nest at most " + std::to_string(kMaxConfigDepth) + " levels of sequences and mappings (a config's limit)";
  }
  return "must have at most " + std::to_string(kMaxConfigNodes) +
         " nodes once its aliases are expanded (a config's limit: aliases that nest aliases multiply)";
}

namespace {

// what kind of thing `path` is, when it is neither a regular file nor a pipe (else "")
std::string not_a_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) return "";  // missing or unreadable: the open below says so
  switch (st.type()) {
    case fs::file_type::regular:
    case fs::file_type::fifo:  // a pipe: `impctl simulate <(...)`
      return "";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// true when every line is blank or a comment (YAML reads such a text as no document)
bool holds_nothing(const std::string& text) {
  bool in_comment = false;
  for (const char c : text) {
    if (c == '\n') {
      in_comment = false;
    } else if (!in_comment) {
      if (c == '#') {
        in_comment = true;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::optional<std::string> read_text_file(const std::string& path, const std::string& field, ParamErrors& errors) {
  if (const std::string kind = not_a_file(path); !kind.empty()) {
    errors.push_back({field, "'" + path + "'", "must be a YAML file; this is " + kind});
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back({field, "'" + path + "'", "must be a readable YAML file"});
    return std::nullopt;
  }
  // one byte past the limit is enough to know (a device such as /dev/zero never ends)
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes) {
    errors.push_back({field, "'" + path + "'",
                      "must be at most " + std::to_string(kMaxConfigBytes) + " bytes (a config's size limit)"});
    return std::nullopt;
  }
  if (holds_nothing(text)) {
    errors.push_back({field, "'" + path + "'",
                      "must hold a YAML document; the file is empty (or only comments), which would run the "
                      "built-in defaults as if they were this file"});
    return std::nullopt;
  }
  return text;
}

namespace {

std::string at_line(const YAML::Mark& mark) {
  return mark.is_null() ? std::string("?") : std::to_string(mark.line + 1);
}

// a key given twice in one mapping, anywhere in the document: each reported once (an alias
// visits its mapping again); bounded because check_config_size has passed (aliases expanded)
void find_duplicate_keys(const YAML::Node& node, const std::string& path, const std::string& field,
                         const std::string& origin, std::set<std::pair<int, int>>& reported, ParamErrors& errors) {
  // mappings in mappings: a config's sections and keys (a points file's items, in its sequence,
  // are checked by its loader, which names the point)
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> first_seen;
  for (const auto& item : node) {
    const std::string name = key_name(item.first);
    const std::string key = path.empty() ? name : path + "." + name;
    if (!name.empty()) {
      const YAML::Mark mark = item.first.Mark();
      const auto [it, fresh] = first_seen.emplace(name, mark);
      if (!fresh && reported.insert({mark.line, mark.column}).second) {
        errors.push_back({key.empty() ? field : key, "'" + origin + "' lines " + at_line(it->second) + " and " + at_line(mark),
                          "must be given once; YAML keeps the first and would ignore the one at line " +
                              at_line(mark)});
      }
    }
    find_duplicate_keys(item.second, key, field, origin, reported, errors);
  }
}

}  // namespace

namespace {

// the parser's events, ignored: only whether a document follows, and where it starts
struct DocumentCounter final : YAML::EventHandler {
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

std::optional<YAML::Node> load_document(const std::string& text, const std::string& field, const std::string& value,
                                        const std::string& origin, ParamErrors& errors) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // a second document: the parser asked for two documents, no more (yaml-cpp 0.7's LoadAll
    // can loop for ever on a malformed text, as one of the fuzzer's inputs showed)
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    if (parser.HandleNextDocument(counter) && parser.HandleNextDocument(counter)) {
      errors.push_back({field, value,
                        "must hold one YAML document; it holds more (a line '---' starts another, at line " +
                            at_line(counter.start) + "), and only the first would be read"});
      return std::nullopt;
    }
  } catch (const YAML::Exception& e) {
    errors.push_back({field, value, syntax_error(e)});
    return std::nullopt;
  }
  if (const std::string why = check_config_size(root); !why.empty()) {
    errors.push_back({field, value, why});
    return std::nullopt;
  }
  const std::size_t before = errors.size();
  std::set<std::pair<int, int>> reported;
  find_duplicate_keys(root, "", field, origin, reported, errors);
  if (errors.size() > before) return std::nullopt;
  return root;
}

namespace {

// the first character of `text` that is not printable ASCII, as "U+XXXX at character N"
// (N from 1, counting UTF-8 characters), or ""
std::string first_unusual_character(const std::string& text) {
  std::size_t index = 0;
  for (std::size_t i = 0; i < text.size(); ++index) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      ++i;
      continue;
    }
    // decode one UTF-8 sequence (a malformed one is shown as its first byte)
    unsigned long code = byte;
    std::size_t length = 1;
    if ((byte & 0xe0) == 0xc0) code = byte & 0x1f, length = 2;
    else if ((byte & 0xf0) == 0xe0) code = byte & 0x0f, length = 3;
    else if ((byte & 0xf8) == 0xf0) code = byte & 0x07, length = 4;
    if (length > 1 && i + length <= text.size()) {
      for (std::size_t k = 1; k < length; ++k) code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3f);
    } else {
      code = byte;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "U+%04lX", code);
    return std::string(hex) + " at character " + std::to_string(index + 1);
  }
  return "";
}

}  // namespace

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& keys) {
  std::string msg = "unknown key";
  if (auto guess = nearest(key, keys)) msg += " (did you mean " + *guess + "?)";
  if (const std::string unusual = first_unusual_character(key); !unusual.empty()) {
    msg += "; it holds " + unusual + ", which is not a printable ASCII character (every key is plain ASCII: "
           "a look-alike letter or a non-breaking space reads the same and is a different key)";
  }
  return msg;
}

std::string syntax_error(const YAML::Exception& e) {
  std::ostringstream os;
  os << "must be valid YAML (line " << e.mark.line + 1 << ", column " << e.mark.column + 1 << ": " << e.msg << ")";
  return os.str();
}

YAML::Node parse_with_overrides(const std::string& text, const std::string& origin,
                                const std::vector<Override>& overrides, const std::vector<std::string>& keys,
                                ParamErrors& errors, bool& parsed) {
  YAML::Node root;
  parsed = false;
  if (text.size() > kMaxConfigBytes) {
    errors.push_back({origin, std::to_string(text.size()) + " bytes",
                      "must be at most " + std::to_string(kMaxConfigBytes) + " bytes (a config's size limit)"});
    return root;
  }
  std::optional<YAML::Node> document = load_document(text, origin, "(file)", origin, errors);
  if (!document) return root;
  root = *document;
  parsed = true;
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);

  for (const auto& o : overrides) {
    if (std::find(keys.begin(), keys.end(), o.key) == keys.end()) {
      errors.push_back({"--set " + o.key, "'" + o.value + "'", unknown_key_message(o.key, keys)});
      continue;
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      errors.push_back({o.key, "'" + o.value + "'", syntax_error(e)});
      continue;
    }
    if (const std::string why = check_config_size(value); !why.empty()) {
      errors.push_back({o.key, "(--set value)", why});
      continue;
    }
    const auto dot = o.key.find('.');
    const std::string section = o.key.substr(0, dot);
    if (root.IsMap() && root[section].IsDefined() && !root[section].IsNull() && !root[section].IsMap()) {
      errors.push_back({section, describe(root[section]), "must be a mapping of keys to values"});
      continue;
    }
    if (!root.IsMap()) continue;
    if (dot == std::string::npos) {
      root[section] = value;
    } else {
      root[section][o.key.substr(dot + 1)] = value;
    }
  }
  return root;
}

void check_known_keys(const YAML::Node& root, const std::vector<std::string>& all_keys, ParamErrors& errors) {
  for (const auto& section : root) {
    const std::string name = detail::key_name(section.first);
    if (name.empty()) {
      errors.push_back({"(document)", describe(section.first), std::string("a section name ") + detail::kNotAPlainKey});
      continue;
    }
    if (!section.second.IsMap()) {
      const bool known = std::any_of(all_keys.begin(), all_keys.end(), [&](const std::string& k) { return k.rfind(name + ".", 0) == 0; });
      errors.push_back({name, describe(section.second),
                               known ? "must be a mapping of keys to values" : detail::unknown_key_message(name, all_keys)});
      continue;
    }
    for (const auto& item : section.second) {
      const std::string item_name = detail::key_name(item.first);
      if (item_name.empty()) {
        errors.push_back({name, describe(item.first), std::string("a key ") + detail::kNotAPlainKey});
        continue;
      }
      const std::string key = name + "." + item_name;
      if (std::find(all_keys.begin(), all_keys.end(), key) == all_keys.end()) {
        errors.push_back({key, describe(item.second), detail::unknown_key_message(key, all_keys)});
      }
    }
  }

}

}  // namespace impctl::yaml::detail
