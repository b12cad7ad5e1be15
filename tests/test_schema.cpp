// The schema (analysis_fields(), scenario_fields()) against the loaders: for every field, values
// of the wrong type and values just outside its documented bounds are rejected with that field
// named. Parameterised over the tables, so a field added there cannot escape these tests, and
// the bounds that docs/parameters.md prints are the bounds the loaders enforce.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>

#include "impctl/yaml/analysis_config.hpp"
#include "impctl/yaml/scenario_config.hpp"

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

ParamErrors load_with(const SchemaField& f, const std::string& value) {
  if (f.scenario) return ScenarioSource::from_string("").load({{f.info.key, value}}).errors;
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
  if (f.type == "integer") return "1.5";
  if (f.type == "[a, b]" || f.type == "[lower, upper]") return "[nan, 0]";
  if (f.type == "[d_M, d_B, d_K]") return "[nan, 0, 0]";
  if (f.type.rfind("2x2 matrix", 0) == 0) return "[nan, 1]";
  return "nan";
}

// values just outside an interval bound ("> a", ">= a", "[a, b]", "(a, b)", "> a, ..."); none
// for a sentence
std::vector<double> outside(const std::string& bounds) {
  double a = 0.0, b = 0.0;
  char open = 0, close = 0;
  int used = 0;
  if (std::sscanf(bounds.c_str(), ">= %lf%n", &a, &used) == 1 && (bounds[used] == '\0' || bounds[used] == ',')) {
    return {a - 1.0};
  }
  if (std::sscanf(bounds.c_str(), "> %lf%n", &a, &used) == 1 && (bounds[used] == '\0' || bounds[used] == ',')) {
    return {a, a - 1.0};
  }
  if (std::sscanf(bounds.c_str(), "%c%lf, %lf%c%n", &open, &a, &b, &close, &used) == 4 && bounds[used] == '\0' &&
      (open == '[' || open == '(') && (close == ']' || close == ')')) {
    std::vector<double> v = {a - 1.0, b + 1.0};
    if (open == '(') v.push_back(a);
    if (close == ')') v.push_back(b);
    return v;
  }
  return {};
}

std::string yaml_number(double v) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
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

TEST_P(Schema, AValueOutsideTheDocumentedBoundsIsRejectedByName) {
  const SchemaField& f = GetParam();
  if (f.info.type.rfind("2x2 matrix", 0) == 0 && f.info.bounds == "symmetric, positive definite") {
    for (const char* bad : {"[[1, 2], [3, 4]]", "[-1, 1]"}) {
      const ParamErrors errors = load_with(f, bad);
      EXPECT_TRUE(names(errors, f.info.key)) << f.info.key << " = " << bad << ":\n" << all(errors);
    }
    return;
  }
  for (double v : outside(f.info.bounds)) {
    const ParamErrors errors = load_with(f, yaml_number(v));
    EXPECT_TRUE(names(errors, f.info.key)) << f.info.key << " = " << v << " (bounds " << f.info.bounds << "):\n"
                                           << all(errors);
  }
}

TEST(SchemaBounds, EveryIntervalBoundParses) {
  // a bound written as an interval must be one the test above understands
  for (const auto& f : all_fields()) {
    const std::string& b = f.info.bounds;
    const bool looks_numeric = !b.empty() && (b[0] == '>' || b[0] == '[' || b[0] == '(');
    if (looks_numeric) {
      EXPECT_FALSE(outside(b).empty()) << f.info.key << ": '" << b << "'";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fields, Schema, ::testing::ValuesIn(all_fields()),
                         [](const ::testing::TestParamInfo<SchemaField>& info) {
                           std::string name = std::string(info.param.scenario ? "scenario_" : "analysis_") + info.param.info.key;
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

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
                           "guarded-nominal.yaml"}) {
    const auto r = ScenarioSource::from_file(std::string(IMPCTL_SOURCE_DIR) + "/configs/" + name).load();
    ASSERT_TRUE(r.ok()) << name;
    EXPECT_TRUE(r.warnings.empty()) << name << ": " << r.warnings.front().message();
  }
  const auto a = AnalysisConfigSource::from_file(std::string(IMPCTL_SOURCE_DIR) + "/configs/paper-1d.yaml").load();
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a.warnings.empty());
}

TEST(DiscreteTimeWarnings, AFastModeAgainstTheStepIsAcceptedWithAWarning) {
  // the impedance against the wall: omega = sqrt((62500 + 1e5) / 100) = 40.3 rad/s; at
  // dt = 20 ms omega dt = 0.81 > 0.5, while the free impedance (25 rad/s) gives exactly 0.5
  const auto r = ScenarioSource::from_string("simulation: {control_period: 0.02}").load();
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(warns(r.warnings, "wall.stiffness"));
  EXPECT_FALSE(warns(r.warnings, "impedance.stiffness"));
  EXPECT_NE(r.warnings.front().message().find("0.806"), std::string::npos) << r.warnings.front().message();
  // a stiff inner loop: sqrt(1e6) = 1000 rad/s at 1 ms
  const auto loop = ScenarioSource::from_string("pb: {p_gain: 1.0e6}").load();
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
