#include "yaml_util.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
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

std::optional<std::string> read_text_file(const std::string& path, const std::string& field, ParamErrors& errors) {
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
  return text;
}

std::string unknown_key_message(const std::string& key, const std::vector<std::string>& keys) {
  std::string msg = "unknown key";
  if (auto guess = nearest(key, keys)) msg += " (did you mean " + *guess + "?)";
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
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    errors.push_back({origin, "(file)", syntax_error(e)});
    return root;
  }
  if (const std::string why = check_config_size(root); !why.empty()) {
    errors.push_back({origin, "(file)", why});
    return YAML::Node();
  }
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
