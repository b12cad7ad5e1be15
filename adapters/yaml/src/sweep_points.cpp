#include "impctl/yaml/sweep_points.hpp"

#include <yaml-cpp/yaml.h>

#include <set>

#include "yaml_util.hpp"

namespace impctl::yaml {

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// a value as the YAML text a --set takes: a scalar as written, a sequence or mapping in flow style
std::string value_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

}  // namespace

std::optional<SweepPoints> parse_sweep_points(const std::string& text, const std::string& path, ParamErrors& errors) {
  const std::size_t before = errors.size();
  const std::optional<YAML::Node> document = detail::load_document(text, "--points", "'" + path + "'", path, errors);
  if (!document) return std::nullopt;
  const YAML::Node root = *document;
  if (!root.IsSequence() || root.size() == 0) {
    errors.push_back({"--points", "'" + path + "'",
                      "must be a non-empty YAML sequence of points, each a mapping of scenario keys to values "
                      "(docs/sweeps.md)"});
    return std::nullopt;
  }
  SweepPoints result;
  result.path = path;
  result.digest = fnv1a(text);
  std::set<std::string> seen_keys;
  for (std::size_t i = 0; i < root.size(); ++i) {
    const YAML::Node p = root[i];
    const std::string where = "'" + path + "' point " + std::to_string(i + 1);
    if (!(p.IsMap() || p.IsNull())) {
      errors.push_back({"--points", where + ": " + detail::describe(p), "must be a mapping of scenario keys to values"});
      continue;
    }
    SweepPoint point;
    std::set<std::string> in_point;
    if (p.IsMap()) {
      for (const auto& kv : p) {
        const std::string key = detail::key_name(kv.first);
        if (key.empty()) {
          errors.push_back({"--points", where, detail::kNotAPlainKey});
          continue;
        }
        if (!in_point.insert(key).second) {
          errors.push_back({"--points", where + " key " + key, "is given twice in the point"});
          continue;
        }
        if (key == "label") {
          if (!kv.second.IsScalar()) {
            errors.push_back({"--points", where + " label " + detail::describe(kv.second), "must be a text"});
          } else {
            point.label = kv.second.Scalar();
          }
          continue;
        }
        if (kv.second.IsNull()) {
          errors.push_back({"--points", where + " key " + key, "has no value (leave the key out to keep the scenario's)"});
          continue;
        }
        point.values.push_back({key, value_text(kv.second)});
        if (seen_keys.insert(key).second) result.keys.push_back(key);
      }
    }
    result.points.push_back(std::move(point));
  }
  if (errors.size() > before) return std::nullopt;
  return result;
}

std::optional<SweepPoints> load_sweep_points(const std::string& path, ParamErrors& errors) {
  const std::optional<std::string> text = detail::read_text_file(path, "--points", errors);
  if (!text) return std::nullopt;
  return parse_sweep_points(*text, path, errors);
}

std::string point_value(const SweepPoint& point, const std::string& key) {
  for (const Override& o : point.values) {
    if (o.key == key) return o.value;
  }
  return "";
}

}  // namespace impctl::yaml
