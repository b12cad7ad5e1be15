// The YAML adapter: both parameter forms, overrides, and every problem reported at once.
#include <gtest/gtest.h>

#include <algorithm>

#include "impctl/yaml/analysis_config.hpp"

namespace impctl::yaml {
namespace {

const char* kMinimal = R"(
plant: {mass: 7.5, damping: 1400, stiffness: 3500}
impedance: {mass: 30, damping: 350, stiffness: 3500}
pb: {p_gain: 4318, d_gain: 92}
im: {p_gain: 13, d_gain: 87, integration_step: 0.01}
)";

bool has_error(const ParamErrors& errors, const std::string& field, const std::string& fragment = "") {
  return std::any_of(errors.begin(), errors.end(), [&](const ParamError& e) {
    return e.field == field && e.message().find(fragment) != std::string::npos;
  });
}

std::string all(const ParamErrors& errors) {
  std::string s;
  for (const auto& e : errors) s += e.message() + "\n";
  return s;
}

TEST(Config, MinimalDocumentGivesThePaperExample) {
  const LoadResult r = AnalysisConfigSource::from_string(kMinimal).load();
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_EQ(to_yaml(r.config), to_yaml(analysis1d::AnalysisConfig{}));
}

TEST(Config, SecondOrderFormEqualsPhysicalForm) {
  const LoadResult r = AnalysisConfigSource::from_string(R"(
plant: {zeta: 2, omega: 20, gain: 0.25}
impedance: {mass: 30, damping: 350, stiffness: 3500}
pb: {p_gain: 4318, d_gain: 92}
im: {p_gain: 13, d_gain: 87, integration_step: 0.01}
)").load();
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_DOUBLE_EQ(r.config.params.plant.mass, 4.0);
  EXPECT_DOUBLE_EQ(r.config.params.plant.stiffness, 1600.0);  // M omega^2
  EXPECT_DOUBLE_EQ(r.config.params.plant.damping, 320.0);     // 2 zeta omega M
}

TEST(Config, OverridesApplyInOrder) {
  const auto source = AnalysisConfigSource::from_string(kMinimal);
  const LoadResult r = source.load({{"impedance.damping", "400"}, {"errors.eps_B", "0.1"}, {"impedance.damping", "500"},
                                    {"robustness.range", "[-2, 3]"}, {"im.predictor", "exact"}});
  ASSERT_TRUE(r.ok()) << all(r.errors);
  EXPECT_DOUBLE_EQ(r.config.params.impedance.damping, 500.0);
  EXPECT_DOUBLE_EQ(r.config.params.errors.eps_b, 0.1);
  EXPECT_DOUBLE_EQ(r.config.robustness.range_lower, -2.0);
  EXPECT_DOUBLE_EQ(r.config.robustness.range_upper, 3.0);
  EXPECT_EQ(r.config.params.im_predictor, IntegrationScheme::kExact);
}

TEST(Config, EveryProblemReportedAtOnce) {
  const LoadResult r = AnalysisConfigSource::from_string(R"(
plant: {mass: -1, damping: 1400}
impedance: {mass: 30, damping: -3, stiffness: .nan}
pb: {p_gain: 4318, d_gain: abc}
im: {p_gain: 13, d_gain: 87, integration_step: 0, predictor: midpoint, colour: red}
errors: {eps_M: -1.5}
accuracy: {samples: 2.5}
extra: 1
)").load();
  EXPECT_TRUE(has_error(r.errors, "plant.mass", "> 0")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "plant.stiffness", "missing")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "impedance.damping", ">= 0")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "impedance.stiffness", "nan")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "pb.d_gain", "must be a number")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "im.integration_step", "> 0")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "im.predictor", "midpoint")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "im.colour", "unknown key")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "errors.eps_M", "> -1")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "accuracy.samples", "integer")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "extra", "unknown key")) << all(r.errors);
  EXPECT_EQ(r.errors.size(), 11u) << all(r.errors);
}

TEST(Config, MissingSectionsAndBothFormsAreErrors) {
  const LoadResult r = AnalysisConfigSource::from_string(R"(
plant: {mass: 1, damping: 1, stiffness: 1, zeta: 1}
)").load();
  EXPECT_TRUE(has_error(r.errors, "plant", "not both")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "impedance", "required")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "pb", "required")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "im", "required")) << all(r.errors);
}

TEST(Config, UnknownKeysGetASuggestion) {
  const LoadResult r = AnalysisConfigSource::from_string(kMinimal).load({{"impedance.dampng", "1"}, {"imp", "1"}});
  EXPECT_TRUE(has_error(r.errors, "--set impedance.dampng", "did you mean impedance.damping?")) << all(r.errors);
  EXPECT_TRUE(has_error(r.errors, "--set imp", "unknown key")) << all(r.errors);
}

TEST(Config, ConfiguredErrorOutsideTheRobustnessRange) {
  const LoadResult r = AnalysisConfigSource::from_string(kMinimal).load({{"errors.eps_B", "3"}, {"robustness.range", "[-1, 1]"}});
  EXPECT_TRUE(has_error(r.errors, "errors.eps_B", "robustness.range")) << all(r.errors);
}

TEST(Config, SyntaxErrorAndMissingFile) {
  const LoadResult syntax = AnalysisConfigSource::from_string("plant: [1\n", "bad.yaml").load();
  ASSERT_EQ(syntax.errors.size(), 1u);
  EXPECT_EQ(syntax.errors[0].field, "bad.yaml");
  EXPECT_NE(syntax.errors[0].constraint.find("line"), std::string::npos);
  const LoadResult missing = AnalysisConfigSource::from_file("/nonexistent/impctl.yaml").load();
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].field, "--config");
}

TEST(Overrides, ParseSweep) {
  ParamErrors errors;
  const auto s = parse_sweep("eps_B=-0.8:0.8:161", errors);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->key, "errors.eps_B");
  EXPECT_EQ(s->count, 161);
  EXPECT_DOUBLE_EQ(s->start, -0.8);
  for (const char* bad : {"eps_B", "eps_B=1:2", "eps_B=1:2:0", "eps_B=a:2:3", "eps_B=1:2:3:4", "=1:2:3", "eps_B=nan:1:3",
                          "eps_B=0:1:2.5"}) {
    ParamErrors e;
    EXPECT_FALSE(parse_sweep(bad, e).has_value()) << bad;
    ASSERT_EQ(e.size(), 1u) << bad;
    EXPECT_EQ(e[0].field, "--sweep");
  }
}

TEST(Overrides, EditDistanceAndNearest) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(nearest("plant.mas", {"plant.mass", "pb.p_gain"}), std::optional<std::string>("plant.mass"));
  EXPECT_FALSE(nearest("zzzzzz", {"plant.mass"}).has_value());
}

}  // namespace
}  // namespace impctl::yaml
