#include "impctl/yaml/analysis_config.hpp"

#include "impctl/analysis1d/sweep.hpp"
#include "yaml_util.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace impctl::yaml {

using analysis1d::AnalysisConfig;
using analysis1d::MassSpringDamper;
using analysis1d::SecondOrderForm;

const std::vector<FieldInfo>& analysis_fields() {
  static const std::vector<FieldInfo> fields = {
      {"plant.mass", "kg", "true plant mass M_p (Eq. 6)", true, "number", "> 0"},
      {"plant.damping", "N s/m", "true plant damping B_p", true, "number", ">= 0"},
      {"plant.stiffness", "N/m", "true plant stiffness K_p", true, "number", ">= 0"},
      {"plant.zeta", "", "or: plant damping ratio zeta_p (Eq. 7), instead of mass/damping/stiffness", false, "number", ">= 0"},
      {"plant.omega", "rad/s", "or: plant natural frequency omega_p", false, "number", ">= 0"},
      {"plant.gain", "1/kg", "or: plant static gain G_p = 1/M_p", false, "number", "> 0"},
      {"impedance.mass", "kg", "desired inertia M_m (Eq. 4)", true, "number", "> 0"},
      {"impedance.damping", "N s/m", "desired damping B_m", true, "number", ">= 0"},
      {"impedance.stiffness", "N/m", "desired stiffness K_m", true, "number", ">= 0"},
      {"impedance.zeta", "", "or: desired damping ratio zeta_m, instead of mass/damping/stiffness", false, "number", ">= 0"},
      {"impedance.omega", "rad/s", "or: desired natural frequency omega_m", false, "number", ">= 0"},
      {"impedance.gain", "1/kg", "or: desired static gain G_m = 1/M_m", false, "number", "> 0"},
      {"pb.p_gain", "1/s^2", "PB-IC inner-loop proportional gain P_PB (Eq. 5)", true, "number", ">= 0"},
      {"pb.d_gain", "1/s", "PB-IC inner-loop derivative gain D_PB", true, "number", ">= 0"},
      {"im.p_gain", "1/s^2", "IM-IC inner-loop proportional gain P_IM (Eq. 20)", true, "number", ">= 0"},
      {"im.d_gain", "1/s", "IM-IC inner-loop derivative gain D_IM", true, "number", ">= 0"},
      {"im.integration_step", "s", "IM-IC integration step Delta t (Eq. 17)", true, "number", "> 0"},
      {"im.predictor", "", "IM-IC one-step integration: euler (the Appendix), semi_implicit_euler, rk4, exact", false, "one of euler, semi_implicit_euler, rk4, exact", ""},
      {"errors.eps_M", "", "relative error of the estimated mass, (M_hat - M_p)/M_p (Eq. 28), > -1", false, "number", "> -1"},
      {"errors.eps_B", "", "relative error of the estimated damping", false, "number", "finite"},
      {"errors.eps_K", "", "relative error of the estimated stiffness", false, "number", "finite"},
      {"robustness.range", "", "[lower, upper] searched for each error's stable interval", false, "[lower, upper]", "lower < upper"},
      {"robustness.direction", "", "optional [d_M, d_B, d_K]: also the stable interval of t along eps + t d", false, "[d_M, d_B, d_K]", "not all zero"},
      {"robustness.tolerance", "", "bisection tolerance of the numerical interval check", false, "number", "> 0"},
      {"robustness.scan_points", "", "grid points over the range before bisection", false, "integer", ">= 3"},
      {"accuracy.force_step", "N", "force step applied to the loop", false, "number", "finite"},
      {"accuracy.x0_step", "m", "virtual-position step applied to the loop", false, "number", "finite"},
      {"accuracy.offset", "m", "initial displacement of the plant from the model", false, "number", "finite"},
      {"accuracy.duration", "s", "horizon of the time responses", false, "number", "> 0"},
      {"accuracy.samples", "", "samples of each time response", false, "integer", "[2, 1000000]"},
  };
  return fields;
}

namespace {

std::vector<std::string> field_keys() {
  std::vector<std::string> keys;
  for (const auto& f : analysis_fields()) keys.push_back(f.key);
  return keys;
}

std::string unknown_key_message(const std::string& key) { return detail::unknown_key_message(key, field_keys()); }

const FieldInfo* find_field(const std::string& key) {
  for (const auto& f : analysis_fields()) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

using detail::describe;
using detail::kMissing;
using detail::scalar_to_double;

// Reads typed values out of a YAML tree, recording every problem with its dotted key.
class Reader {
 public:
  explicit Reader(ParamErrors& errors) : errors_(errors) {}

  void fail(const std::string& key, std::string value, std::string constraint) {
    errors_.push_back({key, std::move(value), std::move(constraint)});
  }

  std::string constraint_with_unit(const std::string& key, const std::string& text) {
    const FieldInfo* f = find_field(key);
    return f && !f->unit.empty() ? text + " [" + f->unit + "]" : text;
  }

  // a number at section[name]; `required` reports absence
  bool number(const YAML::Node& section, const std::string& prefix, const std::string& name, double& out,
              bool required) {
    const std::string key = prefix + "." + name;
    const YAML::Node node = section[name];
    if (!node.IsDefined() || node.IsNull()) {
      if (required) fail(key, kMissing, constraint_with_unit(key, "required: a number"));
      return false;
    }
    double value = 0.0;
    if (!node.IsScalar() || !scalar_to_double(node.Scalar(), value)) {
      fail(key, describe(node), constraint_with_unit(key, "must be a number"));
      return false;
    }
    out = value;
    return true;
  }

  bool integer(const YAML::Node& section, const std::string& prefix, const std::string& name, int& out) {
    double value = 0.0;
    if (!number(section, prefix, name, value, false)) return false;
    if (!(std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e9)) {
      fail(prefix + "." + name, describe(section[name]), "must be an integer");
      return false;
    }
    out = static_cast<int>(value);
    return true;
  }

  // the keys present in a section must be known
  void check_keys(const YAML::Node& section, const std::string& prefix) {
    if (!section.IsMap()) return;
    for (const auto& item : section) {
      const std::string name = detail::key_name(item.first);
      if (name.empty()) {
        fail(prefix, describe(item.first), std::string("a key ") + detail::kNotAPlainKey);
        continue;
      }
      const std::string key = prefix + "." + name;
      if (!find_field(key)) fail(key, describe(item.second), unknown_key_message(key));
    }
  }

  // a section must be a mapping (or absent, if optional). Returned by value: assigning one
  // YAML::Node to another writes through to the referenced node instead of rebinding.
  std::optional<YAML::Node> section(const YAML::Node& root, const std::string& name, bool required) {
    const YAML::Node node = root[name];
    if (!node.IsDefined() || node.IsNull()) {
      if (required) fail(name, kMissing, "required section");
      return std::nullopt;
    }
    if (!node.IsMap()) {
      fail(name, describe(node), "must be a mapping of keys to values");
      return std::nullopt;
    }
    check_keys(node, name);
    return node;
  }

  // plant / impedance: physical form or second-order form
  void mass_spring_damper(const YAML::Node& root, const std::string& name, MassSpringDamper& out) {
    const std::optional<YAML::Node> found = section(root, name, true);
    if (!found) return;
    const YAML::Node& s = *found;
    const bool physical = s["mass"] || s["damping"] || s["stiffness"];
    const bool second_order = s["zeta"] || s["omega"] || s["gain"];
    if (physical && second_order) {
      fail(name, describe(s), "give either mass, damping, stiffness or zeta, omega, gain, not both");
      return;
    }
    if (!second_order) {
      number(s, name, "mass", out.mass, true);
      number(s, name, "damping", out.damping, true);
      number(s, name, "stiffness", out.stiffness, true);
      return;
    }
    SecondOrderForm form;
    const bool z = number(s, name, "zeta", form.zeta, true);
    const bool w = number(s, name, "omega", form.omega, true);
    const bool g = number(s, name, "gain", form.gain, true);
    ParamChecker check(errors_);
    const bool valid = z && w && g && check.nonnegative(name + ".zeta", form.zeta) &&
                       check.nonnegative(name + ".omega", form.omega, "rad/s") &&
                       check.positive(name + ".gain", form.gain, "1/kg");
    if (valid) out = analysis1d::from_second_order(form);
  }

 private:
  ParamErrors& errors_;
};

const std::set<std::string> kSections = {"plant", "impedance", "pb", "im", "errors", "robustness", "accuracy"};

void read_config(const YAML::Node& root, AnalysisConfig& c, ParamErrors& errors) {
  Reader r(errors);
  if (!root.IsMap()) {
    r.fail("(document)", describe(root), "must be a mapping with sections plant, impedance, pb, im");
    return;
  }
  for (const auto& item : root) {
    const std::string name = detail::key_name(item.first);
    if (name.empty()) {
      r.fail("(document)", describe(item.first), std::string("a section name ") + detail::kNotAPlainKey);
      continue;
    }
    if (!kSections.count(name)) r.fail(name, describe(item.second), unknown_key_message(name));
  }
  analysis1d::Params& p = c.params;
  r.mass_spring_damper(root, "plant", p.plant);
  r.mass_spring_damper(root, "impedance", p.impedance);

  if (const auto pb = r.section(root, "pb", true)) {
    const YAML::Node& s = *pb;
    r.number(s, "pb", "p_gain", p.pb.p_gain, true);
    r.number(s, "pb", "d_gain", p.pb.d_gain, true);
  }
  if (const auto im = r.section(root, "im", true)) {
    const YAML::Node& s = *im;
    r.number(s, "im", "p_gain", p.im.p_gain, true);
    r.number(s, "im", "d_gain", p.im.d_gain, true);
    r.number(s, "im", "integration_step", p.im_step, true);
    const YAML::Node pred = s["predictor"];
    if (pred.IsDefined() && !pred.IsNull()) {
      const auto scheme = pred.IsScalar() ? scheme_from_key(pred.Scalar()) : std::nullopt;
      if (scheme) {
        p.im_predictor = *scheme;
      } else {
        r.fail("im.predictor", describe(pred), "must be one of euler, semi_implicit_euler, rk4, exact");
      }
    }
  }
  if (const auto errors_section = r.section(root, "errors", false)) {
    const YAML::Node& s = *errors_section;
    r.number(s, "errors", "eps_M", p.errors.eps_m, false);
    r.number(s, "errors", "eps_B", p.errors.eps_b, false);
    r.number(s, "errors", "eps_K", p.errors.eps_k, false);
  }
  if (const auto robustness = r.section(root, "robustness", false)) {
    const YAML::Node& s = *robustness;
    const YAML::Node range = s["range"];
    if (range.IsDefined() && !range.IsNull()) {
      double lo = 0.0;
      double hi = 0.0;
      if (range.IsSequence() && range.size() == 2 && range[0].IsScalar() && range[1].IsScalar() &&
          scalar_to_double(range[0].Scalar(), lo) && scalar_to_double(range[1].Scalar(), hi)) {
        c.robustness.range_lower = lo;
        c.robustness.range_upper = hi;
      } else {
        r.fail("robustness.range", describe(range), "must be a pair of numbers [lower, upper]");
      }
    }
    const YAML::Node direction = s["direction"];
    if (direction.IsDefined() && !direction.IsNull()) {
      double d[3] = {0.0, 0.0, 0.0};
      bool ok = direction.IsSequence() && direction.size() == 3;
      for (std::size_t i = 0; ok && i < 3; ++i) ok = direction[i].IsScalar() && scalar_to_double(direction[i].Scalar(), d[i]);
      if (ok) {
        c.robustness.has_direction = true;
        c.robustness.direction = {d[0], d[1], d[2]};
      } else {
        r.fail("robustness.direction", describe(direction), "must be three numbers [d_M, d_B, d_K]");
      }
    }
    r.number(s, "robustness", "tolerance", c.robustness.tolerance, false);
    r.integer(s, "robustness", "scan_points", c.robustness.scan_points);
  }
  if (const auto accuracy = r.section(root, "accuracy", false)) {
    const YAML::Node& s = *accuracy;
    r.number(s, "accuracy", "force_step", c.accuracy.force_step, false);
    r.number(s, "accuracy", "x0_step", c.accuracy.x0_step, false);
    r.number(s, "accuracy", "offset", c.accuracy.offset, false);
    r.number(s, "accuracy", "duration", c.accuracy.duration, false);
    r.integer(s, "accuracy", "samples", c.accuracy.samples);
  }
}


}  // namespace

AnalysisConfigSource AnalysisConfigSource::builtin() {
  return from_string(to_yaml(AnalysisConfig{}), "<built-in paper example>");
}

AnalysisConfigSource AnalysisConfigSource::from_file(const std::string& path) {
  AnalysisConfigSource source;
  source.origin_ = path;
  if (auto text = detail::read_text_file(path, "--config", source.source_errors_)) source.text_ = std::move(*text);
  return source;
}

AnalysisConfigSource AnalysisConfigSource::from_string(std::string_view yaml_text, std::string origin) {
  AnalysisConfigSource source;
  source.text_ = std::string(yaml_text);
  source.origin_ = std::move(origin);
  return source;
}

LoadResult AnalysisConfigSource::load(const std::vector<Override>& overrides) const {
  LoadResult result;
  result.errors = source_errors_;
  if (!result.errors.empty()) return result;

  bool parsed = false;
  const YAML::Node root = detail::parse_with_overrides(text_, origin_, overrides, field_keys(), result.errors, parsed);
  if (!parsed) return result;

  try {
    read_config(root, result.config, result.errors);
  } catch (const YAML::Exception& e) {  // a last line: every known path reports instead of throwing
    result.errors.push_back({"(document)", "'" + origin_ + "'", "could not be read: " + std::string(e.what())});
    return result;
  }
  // values that did not parse kept their (valid) defaults, so this adds no duplicate
  const ParamErrors invalid = analysis1d::validate(result.config);
  result.errors.insert(result.errors.end(), invalid.begin(), invalid.end());
  if (result.errors.empty()) result.warnings = analysis1d::discrete_time_warnings(result.config);
  return result;
}

bool sweepable(const std::string& key) {
  if (key == "im.predictor" || key == "robustness.range" || key == "robustness.direction") return false;
  return find_field(key) != nullptr;
}

std::vector<std::pair<double, AnalysisConfig>> load_sweep(const AnalysisConfigSource& source,
                                                          const std::vector<Override>& overrides, const SweepSpec& spec,
                                                          ParamErrors& errors) {
  std::vector<std::pair<double, AnalysisConfig>> points;
  for (double value : analysis1d::linspace(spec.start, spec.stop, spec.count)) {
    std::vector<Override> with_value = overrides;
    with_value.push_back({spec.key, format_number(value)});
    LoadResult point = source.load(with_value);
    for (auto& e : point.errors) {
      e.constraint += " (at --sweep " + spec.name + "=" + format_number(value) + ")";
      errors.push_back(e);
    }
    points.emplace_back(value, point.config);
  }
  return points;
}

std::string to_yaml(const AnalysisConfig& c) {
  const auto n = [](double v) { return format_number(v); };
  const analysis1d::Params& p = c.params;
  std::ostringstream os;
  os << "plant:        # true plant, Eq. 6: M_p xddot = -B_p xdot - K_p x - F_int - U\n"
     << "  mass: " << n(p.plant.mass) << "          # kg\n"
     << "  damping: " << n(p.plant.damping) << "       # N s/m\n"
     << "  stiffness: " << n(p.plant.stiffness) << "     # N/m\n"
     << "impedance:    # desired impedance, Eq. 4: M_m xddot = K_m (x_0 - x) + B_m (xdot_0 - xdot) - F_int\n"
     << "  mass: " << n(p.impedance.mass) << "           # kg\n"
     << "  damping: " << n(p.impedance.damping) << "        # N s/m\n"
     << "  stiffness: " << n(p.impedance.stiffness) << "     # N/m\n"
     << "pb:           # PB-IC inner loop, Eq. 13\n"
     << "  p_gain: " << n(p.pb.p_gain) << "        # 1/s^2\n"
     << "  d_gain: " << n(p.pb.d_gain) << "          # 1/s\n"
     << "im:           # IM-IC inner loop and integration step, Eq. 23\n"
     << "  p_gain: " << n(p.im.p_gain) << "          # 1/s^2\n"
     << "  d_gain: " << n(p.im.d_gain) << "          # 1/s\n"
     << "  integration_step: " << n(p.im_step) << "   # s, Delta t = dt\n"
     << "  predictor: " << scheme_key(p.im_predictor) << "     # euler | semi_implicit_euler | rk4 | exact\n"
     << "errors:       # estimation errors of the controller's plant model, Eq. 28\n"
     << "  eps_M: " << n(p.errors.eps_m) << "\n"
     << "  eps_B: " << n(p.errors.eps_b) << "\n"
     << "  eps_K: " << n(p.errors.eps_k) << "\n"
     << "robustness:\n"
     << "  range: [" << n(c.robustness.range_lower) << ", " << n(c.robustness.range_upper) << "]\n"
     << (c.robustness.has_direction ? "  direction: [" + n(c.robustness.direction.eps_m) + ", " +
                                          n(c.robustness.direction.eps_b) + ", " + n(c.robustness.direction.eps_k) + "]\n"
                                    : std::string())
     << "  tolerance: " << n(c.robustness.tolerance) << "\n"
     << "  scan_points: " << c.robustness.scan_points << "\n"
     << "accuracy:\n"
     << "  force_step: " << n(c.accuracy.force_step) << "     # N\n"
     << "  x0_step: " << n(c.accuracy.x0_step) << "       # m\n"
     << "  offset: " << n(c.accuracy.offset) << "        # m\n"
     << "  duration: " << n(c.accuracy.duration) << "        # s\n"
     << "  samples: " << c.accuracy.samples << "\n";
  return os.str();
}

}  // namespace impctl::yaml
