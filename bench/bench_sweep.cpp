// impctl sweep's engine on 1 and 2 threads: the paper's planar task over 16 points of the end load,
// all three methods, 2 s runs. tools/bench.sh reports the speed-up (real time, 1 thread / N).

#include <benchmark/benchmark.h>

#include "impctl/yaml/scenario_sweep.hpp"

namespace {

using namespace impctl;

void BM_Sweep(benchmark::State& state) {
  yaml::ScenarioSweepSpec spec;
  spec.scenario_path = std::string(IMPCTL_SOURCE_DIR) + "/configs/paper-2d-nominal.yaml";
  spec.sets = {{"simulation.duration", "2"}};
  ParamErrors errors;
  spec.grid = {*yaml::parse_sweep("controller_model.end_mass=2:8:16", errors, "--grid")};
  spec.methods.assign(kAllMethods.begin(), kAllMethods.end());
  const auto sweep = yaml::ScenarioSweep::make(spec, errors);
  if (!sweep) {
    state.SkipWithError("the sweep does not load");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  std::size_t rows = 0;
  for (auto _ : state) {
    yaml::run_sweep(*sweep, 0, sweep->points(), threads,
                    [&](long, const std::vector<std::string>& r) { rows += r.size(); });
  }
  benchmark::DoNotOptimize(rows);
  state.counters["runs"] = static_cast<double>(sweep->runs());
  state.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(sweep->runs()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
