// The schema (analysis_fields(), scenario_fields()) against the loaders: for every field, values
// of the wrong type and values just outside its documented bounds are rejected with that field
// named. Parameterised over the tables, so a field added there cannot escape these tests, and
// the bounds that docs/parameters.md prints are the bounds the loaders enforce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cctype>
#include <cstdio>
#include <limits>

#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "impctl/yaml/scenario_config.hpp"
#include "config_text.hpp"

namespace impctl::yaml {
namespace {

struct SchemaField {
  bool scenario;  // else the 1-D analysis configuration
  FieldInfo info;
};

void PrintTo(const SchemaField& f, std::ostream* os) { *os << (f.scenario ? "scenario " : "analysis ") << f.info.key; }

std::vector<SchemaField> all_fields() {
  std::vector<SchemaField> v;
  for (const auto& f : analysis_fields()) v.push_back({false, f});
  for (const auto& f : scenario_fields()) v.push_back({true, f});
  return v;
}

// an analysis document whose plant and impedance sections take the form of `key`
std::string analysis_base(const std::string& key) {
  const bool second_order = key.ends_with(".zeta") || key.ends_with(".omega") || key.ends_with(".gain");
  if (second_order) {
    return "plant: {zeta: 4.3205, omega: 21.6025, gain: 0.1333}\n"
           "impedance: {zeta: 0.5401, omega: 10.8012, gain: 0.0333}\n"
           "pb: {p_gain: 4318, d_gain: 92}\nim: {p_gain: 13, d_gain: 87, integration_step: 0.01}\n";
  }
  return "plant: {mass: 7.5, damping: 1400, stiffness: 3500}\nimpedance: {mass: 30, damping: 350, stiffness: 3500}\n"
         "pb: {p_gain: 4318, d_gain: 92}\nim: {p_gain: 13, d_gain: 87, integration_step: 0.01}\n";
}

// the overrides that give `key` the value; start.q is the start on the paper's file without its
// start.x and start.elbow (else start.q would be their seed, which start.elbow replaces)
std::vector<Override> setting(const std::string& key, const std::string& value) {
  std::vector<Override> o = {{key, value}};
  if (key == "start.q") o.insert(o.begin(), {{"start.x", ""}, {"start.elbow", ""}});
  return o;
}

ParamErrors load_with(const SchemaField& f, const std::string& value) {
  if (f.scenario) return ScenarioSource::from_string(test::on_paper_nominal("")).load(setting(f.info.key, value)).errors;
  return AnalysisConfigSource::from_string(analysis_base(f.info.key)).load({{f.info.key, value}}).errors;
}

// the field, or one entry of it (guard.max_torque[1])
bool names(const ParamErrors& errors, const std::string& key) {
  return std::any_of(errors.begin(), errors.end(),
                     [&](const ParamError& e) { return e.field == key || e.field.rfind(key + "[", 0) == 0; });
}

std::string all(const ParamErrors& errors) {
  std::string s;
  for (const auto& e : errors) s += "  " + e.message() + "\n";
  return s.empty() ? "  (accepted)\n" : s;
}

// a value of the wrong type (or a non-finite one) for the field's type
std::string wrong_type(const FieldInfo& f) {
  if (f.type == "boolean") return "perhaps";
  if (f.type.rfind("one of", 0) == 0) return "bogus";
  if (f.type == "path" || f.type == "name") return "[1, 2]";
  if (f.type == "integer") return "1.5";
  if (f.type == "[a, b]" || f.type == "[lower, upper]") return "[nan, 0]";
  if (f.type == "[d_M, d_B, d_K]") return "[nan, 0, 0]";
  if (f.type.rfind("m x m matrix", 0) == 0 || f.type.rfind("n x n matrix", 0) == 0) return "[nan, 1]";
  if (f.type == "[x, y, z]") return "[nan, 0, 0]";
  return "nan";
}

std::string yaml_number(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

double below(double a) { return std::nextafter(a, -std::numeric_limits<double>::infinity()); }
double above(double a) { return std::nextafter(a, std::numeric_limits<double>::infinity()); }

// One value that must be rejected: the overrides that make it (the field itself, and for a
// cross-field bound the other field too), and whether it breaks a bound (else the type).
struct BadCase {
  std::vector<Override> overrides;
  std::string what;
};

// values just outside an interval ("> a", ">= a", "[a, b]", "(a, b)"): the next representable
// double beyond each end (for an integer field, the next integer), and in `rest` what follows
// the interval after ", " (a cross-field condition); nullopt when `bounds` is no interval
std::optional<std::vector<double>> outside_interval(const std::string& bounds, bool integer, std::string& rest) {
  double a = 0.0, b = 0.0;
  char open = 0, close = 0;
  int used = 0;
  const auto ends_here = [&](int at) {
    const std::string tail = bounds.substr(static_cast<std::size_t>(at));
    if (tail.empty()) return true;
    if (tail.rfind(", ", 0) != 0) return false;
    rest = tail.substr(2);
    return true;
  };
  const auto lower = [&](double x) { return integer ? x - 1.0 : below(x); };
  const auto upper = [&](double x) { return integer ? x + 1.0 : above(x); };
  rest.clear();
  if (std::sscanf(bounds.c_str(), ">= %lf%n", &a, &used) == 1 && ends_here(used)) return std::vector<double>{lower(a)};
  if (std::sscanf(bounds.c_str(), "> %lf%n", &a, &used) == 1 && ends_here(used)) return std::vector<double>{a, lower(a)};
  if (std::sscanf(bounds.c_str(), "%c%lf, %lf%c%n", &open, &a, &b, &close, &used) == 4 && ends_here(used) &&
      (open == '[' || open == '(') && (close == ']' || close == ')')) {
    std::vector<double> v = {lower(a), upper(b)};
    if (open == '(') v.push_back(a);
    if (close == ')') v.push_back(b);
    return v;
  }
  return std::nullopt;
}

// the planar task's shapes: m = 2 task coordinates, n = 2 joints
// the planar scenario's m x m and n x n matrices are 2 x 2 (the task x, y; two joints)
bool is_matrix(const FieldInfo& f) {
  return f.type.rfind("m x m matrix (m", 0) == 0 || f.type.rfind("n x n matrix (n", 0) == 0;
}
bool is_world_vector(const FieldInfo& f) { return f.type == "[x, y, z]"; }
bool is_per_joint(const FieldInfo& f) { return f.type.rfind("a number (each joint)", 0) == 0; }
bool is_pair(const FieldInfo& f) { return f.type == "[a, b]" || f.type == "a list of m"; }  // m = 2 here
bool is_3x3(const FieldInfo& f) { return f.type.rfind("3 x 3 matrix", 0) == 0; }
bool is_wrench(const FieldInfo& f) { return f.type == "[fx, fy, fz, nx, ny, nz]"; }

// Every value of `f` that must be rejected beyond the wrong type: just outside each bound, and
// the wrong size for vectors and matrices. Empty: the bounds text is one this test does not
// know, which fails EveryFieldHasAFailingCase.
std::vector<BadCase> bad_cases(const FieldInfo& f) {
  std::vector<BadCase> v;
  const auto one = [&](const std::string& value, const std::string& what) { v.push_back({setting(f.key, value), what}); };
  const std::string& b = f.bounds;
  const bool integer = f.type == "integer";
  if (f.type == "boolean") {
    if (b.empty()) one("1", "a number for a boolean");  // the type is the whole constraint
    return v;
  }
  if (f.type.rfind("one of ", 0) == 0) {
    if (!b.empty()) return {};
    // the first option, misspelt by one letter: near, and still not a member
    const std::string first = f.type.substr(7, f.type.find(',') == std::string::npos ? std::string::npos : f.type.find(',') - 7);
    one(first + "x", "not a member");
    std::string upper = first;
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    one(upper, "a member in capitals: the options are case-sensitive");
    one("[" + first + "]", "a list of one member");
    return v;
  }
  if (b.empty()) return {};  // a number, vector or matrix must say its bounds
  if (f.type == "path" && b == "a URDF (.urdf), an MJCF (.xml) or paper-two-link") {
    one("models/arm.stl", "neither a URDF nor an MJCF");
    one("paper-two-links", "the analytic arm's name, misspelt");
    one("/nonexistent/arm.urdf", "a URDF that is not there");
    return v;
  }
  if (f.type == "path" && b == "an MJCF (.xml) of the same arm") {
    one("models/panda.urdf", "a URDF");
    one("models/panda", "no suffix");
    return v;
  }
  if (f.type == "name" && b == "a site of robot.mjcf") {
    one("tip", "without robot.mjcf (the paper's arm)");
    return v;
  }
  if (f.type == "axes" && b == "translations, or all three rotations with all three translations") {
    one("x,rx", "a rotation without the others");
    one("x,y,z,rx,ry", "two of the three rotations");
    one("x,x", "an axis twice");
    one("q", "no such axis");
    return v;
  }
  if (f.type == "[roll, pitch, yaw]" && b == "finite") {
    one("[0, 0]", "two angles");
    one("[0, 0, .inf]", "infinite");
    return v;
  }
  if (f.type == "name") {
    const std::string section = f.key.substr(0, f.key.find('.'));
    const bool tip = f.key == section + ".tip";
    if (b != (tip ? "a link of " : "a site of ") + section + ".model") return {};
    const std::string file = std::string(IMPCTL_SOURCE_DIR) + (tip ? "/models/two_link.urdf" : "/models/two_link.xml");
    v.push_back({{{section + ".model", file}, {f.key, "nope"}}, "not in the file"});
    one("tip", "without " + section + ".model");
    return v;
  }
  if (f.type == "number" || integer) {
    if (b == "finite") {
      one(".inf", "infinite");
      one("-.inf", "infinite");
      return v;
    }
    if (b == "[0, task.period / 2)") {
      one(yaml_number(below(0.0)), "just below 0");
      one("1", "task.period / 2, with the period 2 s");
      v.push_back({{{f.key, "0.5"}, {"task.period", "1"}}, "task.period / 2, with the period 1 s"});
      return v;
    }
    std::string rest;
    const auto out = outside_interval(b, integer, rest);
    if (!out) return {};
    for (double x : *out) one(yaml_number(x), "just outside " + b);
    if (rest == "a whole multiple of simulation.plant_step (to 1e-9 relative)") {
      v.push_back({{{f.key, "0.00015"}, {"simulation.plant_step", "0.0001"}}, "1.5 plant steps"});
      v.push_back({{{f.key, yaml_number(1e-3 * (1.0 + 2e-9))}, {"simulation.plant_step", "0.0001"}},
                   "10 plant steps but for 2e-9"});
      v.push_back({{{f.key, "0.001"}, {"simulation.plant_step", "0.0011"}}, "less than one plant step"});
    } else if (!rest.empty()) {
      return {};
    }
    return v;
  }
  if (is_world_vector(f)) {  // [x, y, z] in W, or [x, y] with z = 0
    one("[1, 2, 3, 4]", "four entries");
    one("[1]", "one entry");
    if (b == "finite") {
      one("[.inf, 0, 0]", "infinite");
      one("[0, 0, -.inf]", "infinite z");
      one("[0, -.inf]", "infinite, in the plane");
    } else if (b == "a unit vector (to 1e-9)") {
      one("[1, 0, 0.1]", "not unit");
      one("[0, 0, 0]", "zero");
      one("[0, 0]", "zero, in the plane");
      one("[0, 0, " + yaml_number(1.0 + 2e-9) + "]", "longer than one by 2e-9");
      one("[0, " + yaml_number(-(1.0 - 2e-9)) + "]", "shorter than one by 2e-9, in the plane");
    } else {
      return {};
    }
    return v;
  }
  if (is_pair(f)) {
    one("[1, 2, 3]", "three entries");
    one("[1]", "one entry");
    if (b == "finite") {
      one("[.inf, 0]", "infinite");
      one("[0, -.inf]", "infinite");
    } else if (b == "reachable") {
      one("[0.71, 0]", "beyond l1 + l2 = 0.7 m");
      one("[0.05, 0]", "inside |l1 - l2| = 0.1 m");
      one("[.inf, 0]", "infinite");
    } else if (b == "a unit vector (to 1e-9)") {
      one("[1, 0.1]", "not unit");
      one("[0, 0]", "zero");
      one("[" + yaml_number(1.0 + 2e-9) + ", 0]", "longer than one by 2e-9");
      one("[0, " + yaml_number(-(1.0 - 2e-9)) + "]", "shorter than one by 2e-9");
    } else {
      return {};
    }
    return v;
  }
  if (is_wrench(f) && b == "finite") {
    one("[1, 2, 3]", "three entries");
    one("[0, 0, 0, 0, 0, .inf]", "infinite");
    return v;
  }
  if (is_3x3(f) && b == "symmetric, positive semi-definite") {
    one("[1, 2]", "two diagonal entries");
    one("[[1, 2, 0], [0, 1, 0], [0, 0, 1]]", "not symmetric");
    one("[1, 1, -1e-6]", "slightly negative");
    one("[1, 1, .inf]", "infinite");
    return v;
  }
  if (is_matrix(f)) {
    one("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "3 x 3");
    one("[1, 2, 3]", "three diagonal entries");
    one("[[1, 0], [0, .inf]]", "infinite");
    one("[[1, 2], [3, 4]]", "not symmetric");
    one("[[1, " + yaml_number(above(2.0)) + "], [2, 1]]", "symmetric but for an ulp");
    one("[[1, 2], [2, 1]]", "symmetric, indefinite");
    if (b == "symmetric, positive definite") {
      one("0", "zero: semi-definite only");
      one("[1, 0]", "singular");
      one("[1, " + yaml_number(below(0.0)) + "]", "negative by an ulp");
    } else if (b == "symmetric, positive semi-definite") {
      one("[1, -1e-6]", "slightly negative");
      one("-1", "negative definite");
    } else {
      return {};
    }
    return v;
  }
  if (is_per_joint(f)) {
    one("[1, 2, 3]", "three joints");
    if (b == "below guard.joint_max") {
      v.push_back({{{f.key, "1"}, {"guard.joint_max", "1"}}, "equal to joint_max"});
      v.push_back({{{f.key, "[0, 1]"}, {"guard.joint_max", "[1, " + yaml_number(below(1.0)) + "]"}}, "above joint_max by an ulp"});
      one(".inf", "infinite, with joint_max infinite");
      return v;
    }
    if (b == "above guard.joint_min") {
      v.push_back({{{f.key, "-1"}, {"guard.joint_min", "-1"}}, "equal to joint_min"});
      one("-.inf", "minus infinity, with joint_min minus infinity");
      return v;
    }
    if (b == "finite") {
      one("[1, .inf]", "infinite, joint 2");
      one("-.inf", "minus infinity, both joints");
      return v;
    }
    if (b == "within the joints' ranges") {  // the paper's arm has none: the entries must be finite
      one("[0, .inf]", "infinite, joint 2");
      return v;
    }
    std::string rest;
    const auto out = outside_interval(b, false, rest);
    if (!out || !rest.empty()) return {};
    for (double x : *out) {
      one(yaml_number(x), "just outside " + b + ", both joints");
      one("[1, " + yaml_number(x) + "]", "just outside " + b + ", joint 2");
    }
    one("[1, .inf]", "infinite");
    return v;
  }
  if (f.type == "[lower, upper]" && b == "lower < upper") {
    one("[1, 1]", "empty");
    one("[1, " + yaml_number(below(1.0)) + "]", "reversed by an ulp");
    one("[-5]", "one entry");
    return v;
  }
  if (f.type == "[d_M, d_B, d_K]" && b == "not all zero") {
    one("[0, 0, 0]", "all zero");
    one("[1, 0]", "two entries");
    return v;
  }
  return {};
}

ParamErrors load_case(const SchemaField& f, const BadCase& c) {
  if (f.scenario) return ScenarioSource::from_string(test::on_paper_nominal("")).load(c.overrides).errors;
  return AnalysisConfigSource::from_string(analysis_base(f.info.key)).load(c.overrides).errors;
}

std::string show(const BadCase& c) {
  std::string s;
  for (const auto& o : c.overrides) s += (s.empty() ? "" : ", ") + o.key + " = " + o.value;
  return s + " (" + c.what + ")";
}

class Schema : public ::testing::TestWithParam<SchemaField> {};

TEST_P(Schema, TheFieldIsDocumented) {
  const FieldInfo& f = GetParam().info;
  EXPECT_FALSE(f.description.empty()) << f.key;
  EXPECT_FALSE(f.type.empty()) << f.key;
  EXPECT_NE(f.key.find('.'), std::string::npos) << f.key;
}

TEST_P(Schema, AValueOfTheWrongTypeIsRejectedByName) {
  const SchemaField& f = GetParam();
  const std::string bad = wrong_type(f.info);
  const ParamErrors errors = load_with(f, bad);
  EXPECT_TRUE(names(errors, f.info.key)) << f.info.key << " = " << bad << ":\n" << all(errors);
}

TEST_P(Schema, EveryFieldHasAFailingCase) {
  // a field whose bounds this test cannot turn into values to reject would escape it
  EXPECT_FALSE(bad_cases(GetParam().info).empty())
      << GetParam().info.key << ": type '" << GetParam().info.type << "', bounds '" << GetParam().info.bounds
      << "': no value that must be rejected (say its bounds in a form tests/test_schema.cpp knows)";
}

TEST_P(Schema, AValueJustOutsideTheDocumentedBoundsIsRejectedByName) {
  const SchemaField& f = GetParam();
  for (const BadCase& c : bad_cases(f.info)) {
    const ParamErrors errors = load_case(f, c);
    EXPECT_TRUE(names(errors, f.info.key)) << show(c) << ", bounds '" << f.info.bounds << "':\n" << all(errors);
    if (c.what.rfind("just outside", 0) == 0) {
      // read as a number and refused by the bound, not mistaken for the wrong type
      for (const ParamError& e : errors) {
        const bool type_error = e.constraint == "must be a number" || e.constraint.rfind("must be a number [", 0) == 0;
        EXPECT_FALSE(type_error) << show(c) << ": " << e.message();
        EXPECT_NE(e.constraint, "must be an integer") << show(c) << ": " << e.message();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fields, Schema, ::testing::ValuesIn(all_fields()),
                         [](const ::testing::TestParamInfo<SchemaField>& info) {
                           std::string name = std::string(info.param.scenario ? "scenario_" : "analysis_") + info.param.info.key;
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

// ---- every key of the scenario table (scenario_config.hpp) on the Panda's file too
// (configs/panda-wall.yaml, 7 joints, the full pose): documented in the table and in
// docs/parameters.md, and read by the loader (a value of the wrong type is refused by its name).
// Its bounds are checked above, on the paper's file.

std::string repository_text(const std::string& relative) { return test::source_text(relative); }
std::string panda_text() { return test::config_text("configs/panda-wall.yaml"); }

class RobotSchema : public ::testing::TestWithParam<FieldInfo> {};

TEST_P(RobotSchema, TheKeyIsDocumentedInTheTableAndTheParametersPage) {
  const FieldInfo& f = GetParam();
  EXPECT_FALSE(f.description.empty()) << f.key;
  EXPECT_FALSE(f.type.empty()) << f.key;
  static const std::string page = repository_text("docs/parameters.md");
  EXPECT_NE(page.find("| `" + f.key + "` |"), std::string::npos) << f.key << " is not in docs/parameters.md";
}

TEST_P(RobotSchema, TheLoaderReadsTheKey) {
  const FieldInfo& f = GetParam();
  const std::string bad = f.type == "axes" ? "x,q" : wrong_type(f);
  const ParamErrors errors = yaml::ScenarioSource::from_string(panda_text(), "panda-wall.yaml").load({{f.key, bad}}).errors;
  EXPECT_TRUE(names(errors, f.key)) << f.key << " = " << bad << ":\n" << all(errors);
}

INSTANTIATE_TEST_SUITE_P(Fields, RobotSchema, ::testing::ValuesIn(scenario_fields()),
                         [](const ::testing::TestParamInfo<FieldInfo>& info) {
                           std::string name = "robot_" + info.param.key;
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

// A file in the old planar layout (before one schema served every arm) is refused, each old key
// by its name with the key that replaces it: no silent reinterpretation
TEST(Schema, AnOldPlanarKeyIsRefusedNamingItsNewKey) {
  const ScenarioLoadResult r = ScenarioSource::from_string(R"(
robot: {end_mass: 8}
task: {x_outside: 0.45, x_inside: 0.505, y_low: 0, y_high: 0.2, period: 2}
start: {elbow: up}
)").load();
  ASSERT_FALSE(r.ok());
  const std::pair<const char*, const char*> renamed[] = {{"task.x_outside", "start.x"}, {"task.y_low", "start.x"},
                                                         {"task.x_inside", "task.depth"}, {"task.y_high", "task.slide_length"}};
  for (const auto& pair : renamed) {
    const std::string old_key = pair.first, new_key = pair.second;  // (a lambda cannot capture a binding in C++17)
    EXPECT_TRUE(std::any_of(r.errors.begin(), r.errors.end(), [&](const ParamError& e) {
      return e.field == old_key && e.constraint.find("give " + new_key) != std::string::npos;
    })) << old_key << ":\n" << all(r.errors);
  }
  // the arm it meant is the paper's, now named
  EXPECT_TRUE(std::any_of(r.errors.begin(), r.errors.end(), [](const ParamError& e) {
    return e.field == "robot.model" && e.constraint.find("paper-two-link") != std::string::npos;
  })) << all(r.errors);
  // as overrides too, and every retired key is in the list the docs print
  for (const auto& pair : renamed) {
    const std::string old_key = pair.first;
    const ParamErrors e = ScenarioSource::from_string(test::on_paper_nominal("")).load({{old_key, "0.1"}}).errors;
    EXPECT_TRUE(names(e, old_key)) << old_key << ":\n" << all(e);
    EXPECT_TRUE(std::any_of(retired_scenario_keys().begin(), retired_scenario_keys().end(),
                            [&](const auto& k) { return k.first == old_key; }));
  }
  EXPECT_EQ(retired_scenario_keys().size(), std::size(renamed));
}

// and the 1-D config's keys are on the parameters page too
TEST(Schema, EveryKeyOfEveryTableIsOnTheParametersPage) {
  const std::string page = repository_text("docs/parameters.md");
  for (const SchemaField& f : all_fields()) {
    EXPECT_NE(page.find("| `" + f.info.key + "` |"), std::string::npos) << f.info.key;
  }
}

}  // namespace
}  // namespace impctl::yaml

namespace impctl::yaml {
namespace {

bool warns(const ParamErrors& w, const std::string& field) {
  return std::any_of(w.begin(), w.end(), [&](const ParamError& e) { return e.field == field; });
}

TEST(DiscreteTimeWarnings, TheShippedConfigurationsHaveNone) {
  for (const char* name : {"paper-2d-nominal.yaml", "paper-2d-double-load.yaml", "paper-2d-double-stiffness.yaml",
                           "paper-2d-double-load-fast-approach.yaml", "paper-2d-double-stiffness-servo.yaml",
                           "guarded-nominal.yaml", "panda-wall.yaml", "panda-wall-heavy-tool.yaml",
                           "panda-wall-stiff.yaml"}) {
    const auto r = ScenarioSource::from_string(test::config_text(std::string("configs/") + name), name).load();
    ASSERT_TRUE(r.ok()) << name << ": " << r.errors.front().message();
    EXPECT_TRUE(r.warnings.empty()) << name << ": " << r.warnings.front().message();
  }
  const auto a = AnalysisConfigSource::from_file(std::string(IMPCTL_SOURCE_DIR) + "/configs/paper-1d.yaml").load();
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a.warnings.empty());
}

TEST(DiscreteTimeWarnings, AFastModeAgainstTheStepIsAcceptedWithAWarning) {
  // the impedance against the wall: omega = sqrt((62500 + 1e5) / 100) = 40.3 rad/s; at
  // dt = 20 ms omega dt = 0.81 > 0.5, while the free impedance (25 rad/s) gives exactly 0.5
  const auto r = ScenarioSource::from_string(test::on_paper_nominal("simulation: {control_period: 0.02}")).load();
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(warns(r.warnings, "wall.stiffness"));
  EXPECT_FALSE(warns(r.warnings, "impedance.stiffness"));
  EXPECT_NE(r.warnings.front().message().find("0.806"), std::string::npos) << r.warnings.front().message();
  // a stiff inner loop: sqrt(1e6) = 1000 rad/s at 1 ms
  const auto loop = ScenarioSource::from_string(test::on_paper_nominal("pb: {p_gain: 1.0e6}")).load();
  ASSERT_TRUE(loop.ok());
  EXPECT_TRUE(warns(loop.warnings, "pb.p_gain"));
  EXPECT_FALSE(warns(loop.warnings, "im.p_gain"));
  // IM-IC's step, in the 1-D analysis: omega_m = sqrt(3500 / 30) = 10.8 rad/s, so 50 ms gives 0.54
  const auto a = AnalysisConfigSource::builtin().load({{"im.integration_step", "0.05"}});
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(warns(a.warnings, "im.integration_step"));
  EXPECT_TRUE(AnalysisConfigSource::builtin().load({{"im.integration_step", "0.045"}}).warnings.empty());
}

}  // namespace
}  // namespace impctl::yaml
