// Threads: the sweep's pool on the built-in and the MuJoCo plants. make test runs these in the
// release and sanitizer builds; make test-tsan runs them (and the CLI's sweeps) under
// ThreadSanitizer, which reports any data race between the threads.
#include <gtest/gtest.h>

#include <mutex>
#include <string>
#include <vector>

#include "impctl/mujoco/scenario_plant.hpp"
#include "impctl/yaml/scenario_sweep.hpp"

namespace impctl {
namespace {

struct Rows {
  std::vector<long> order;  ///< the indices in the order sink saw them
  std::vector<std::string> text;
};

Rows sweep_rows(const yaml::ScenarioSweep& sweep, int jobs) {
  Rows r;
  yaml::SweepProgress progress;
  const long next = yaml::run_sweep(
      sweep, 0, sweep.points(), jobs,
      [&](long index, const std::vector<std::string>& rows) {
        r.order.push_back(index);
        r.text.insert(r.text.end(), rows.begin(), rows.end());
      },
      nullptr, &progress);
  EXPECT_EQ(next, sweep.points());
  EXPECT_EQ(progress.points_done.load(), sweep.points());
  return r;
}

std::unique_ptr<yaml::ScenarioSweep> paper_sweep(const std::string& plant) {
  ParamErrors errors;
  yaml::ScenarioSweepSpec spec;
  spec.scenario_path = IMPCTL_SOURCE_DIR "/configs/paper-2d-nominal.yaml";
  spec.sets = {{"simulation.duration", "0.4"}};
  spec.grid.push_back(*yaml::parse_sweep("wall.stiffness=5e4:2e5:3", errors, "--grid"));
  spec.grid.push_back(*yaml::parse_sweep("controller_model.end_mass=2:4:2", errors, "--grid"));
  spec.methods = {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel};
  spec.plant = plant;
  if (plant == "mujoco") {
    spec.plant_maker = mujoco::make_mujoco_plant_or_throw;
  }
  EXPECT_TRUE(errors.empty()) << errors.front().message();
  auto sweep = yaml::ScenarioSweep::make(spec, errors);
  EXPECT_TRUE(errors.empty()) << errors.front().message();
  return sweep;
}

TEST(Threads, TheSweepsPoolGivesTheRowsOfOneThreadInOrder) {
  for (const std::string plant : {"builtin", "mujoco"}) {
    const auto sweep = paper_sweep(plant);
    ASSERT_TRUE(sweep);
    ASSERT_EQ(sweep->points(), 6);
    const Rows one = sweep_rows(*sweep, 1);
    const Rows four = sweep_rows(*sweep, 4);  // more threads than points of work per thread
    ASSERT_EQ(one.text.size(), 18u) << plant;
    EXPECT_EQ(four.text, one.text) << plant << ": the rows depend on the threads";
    for (long i = 0; i < sweep->points(); ++i) {
      EXPECT_EQ(four.order[static_cast<std::size_t>(i)], i) << plant << ": the sink saw the points out of order";
    }
    // and the pool's rows are the rows of each point computed alone
    for (long i = 0; i < sweep->points(); ++i) {
      const std::vector<std::string> alone = sweep->point_rows(i);
      for (std::size_t m = 0; m < alone.size(); ++m) EXPECT_EQ(alone[m], one.text[static_cast<std::size_t>(i) * 3 + m]);
    }
  }
}

}  // namespace
}  // namespace impctl
