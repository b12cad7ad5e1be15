// The impctl.simulate/2 document (impctl/json/simulate_json.hpp), one builder for every kind of
// scenario: its keys, each run's fields in the order given, the task's context at the top level,
// and a context that would overwrite one of the document's own keys refused.
#include <gtest/gtest.h>

#include "impctl/json/analysis_json.hpp"
#include "impctl/json/simulate_json.hpp"

namespace impctl {
namespace {

TEST(SimulateJson, TheDocumentOfEachRunInOrderWithItsTasksContext) {
  std::vector<std::pair<Method, SimulationResult>> runs(2);
  runs[0].first = Method::kPositionBased;
  runs[0].second.sample_count = 4001;
  runs[0].second.metrics.contact_losses = 3;
  runs[1].first = Method::kDynamicsBased;
  runs[1].second.sample_count = 17;
  runs[1].second.metrics.status = "stopped at t = 0.016 s";
  const nlohmann::json doc =
      io::simulate_json("configs/x.yaml", "wall: {}\n", {{"task_axes", "x,y,z"}}, runs, "mujoco");
  EXPECT_EQ(doc["schema"], "impctl.simulate/2");
  EXPECT_EQ(doc["scenario_file"], "configs/x.yaml");
  EXPECT_EQ(doc["scenario_yaml"], "wall: {}\n");
  EXPECT_EQ(doc["task_axes"], "x,y,z");
  EXPECT_EQ(doc["impctl"], io::version_json());
  ASSERT_EQ(doc["runs"].size(), 2u);
  EXPECT_EQ(doc["runs"][0]["method"], "PB-IC");
  EXPECT_EQ(doc["runs"][0]["key"], "pb");
  EXPECT_EQ(doc["runs"][0]["samples"], 4001);
  EXPECT_EQ(doc["runs"][0]["plant"], "mujoco");
  EXPECT_EQ(doc["runs"][0]["metrics"], io::to_json(runs[0].second.metrics));
  EXPECT_EQ(doc["runs"][0]["metrics"]["contact_losses"], 3);
  EXPECT_EQ(doc["runs"][1]["method"], "DB-IC");
  EXPECT_EQ(doc["runs"][1]["metrics"]["status"], "stopped at t = 0.016 s");
  EXPECT_EQ(doc.size(), 6u);  // impctl, schema, scenario_file, scenario_yaml, runs, and the context's one
  EXPECT_THROW(io::simulate_json("a", "b", {{"runs", 1}}, runs, "builtin"), std::invalid_argument);
}

}  // namespace
}  // namespace impctl
