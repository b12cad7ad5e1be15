// The latency of one control update, cycle by cycle (issue 14): each method's bare update timed
// alone over 10^6 cycles of inputs recorded from a closed-loop run of the same task and method
// (the paper's planar task; the Panda wall task through KDL), replayed in order and restarted
// (reset) at the end of the record. Reported: the median, p99, p99.99 and the maximum, and the
// cost of the clock pair itself (steady_clock, read around an empty body), which every figure
// includes. The thread is pinned to the last CPU while it runs.
#include <benchmark/benchmark.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "bench_scenarios.hpp"

namespace {

using namespace impctl;
using Clock = std::chrono::steady_clock;
constexpr int kCycles = 1'000'000;

struct Pinned {  // to the last CPU, restored on leaving
  cpu_set_t before;
  Pinned() {
    sched_getaffinity(0, sizeof(before), &before);
    cpu_set_t one;
    CPU_ZERO(&one);
    int last = 0;
    for (int c = 0; c < CPU_SETSIZE; ++c) {
      if (CPU_ISSET(c, &before)) last = c;
    }
    CPU_SET(last, &one);
    sched_setaffinity(0, sizeof(one), &one);
  }
  ~Pinned() { sched_setaffinity(0, sizeof(before), &before); }
};

void report(benchmark::State& state, std::vector<double>& ns, const std::vector<double>& clock_ns) {
  const auto at = [](std::vector<double>& v, double p) {
    const auto k = static_cast<std::ptrdiff_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[static_cast<std::size_t>(k)];
  };
  std::vector<double> c = clock_ns;
  state.counters["median_ns"] = at(ns, 0.5);
  state.counters["p99_ns"] = at(ns, 0.99);
  state.counters["p9999_ns"] = at(ns, 0.9999);
  state.counters["max_ns"] = *std::max_element(ns.begin(), ns.end());
  state.counters["clock_ns"] = at(c, 0.5);
  state.counters["cycles"] = static_cast<double>(ns.size());
}

void time_cycles(benchmark::State& state, const ImpedanceController& controller, const std::vector<ControllerInput>& in) {
  ControllerData data = controller.make_data();
  ControllerOutput out = controller.make_output();
  std::vector<double> ns(kCycles), clock_ns(kCycles / 100);
  const Pinned pinned;
  for (auto _ : state) {
    const auto start = Clock::now();
    controller.reset(in.front(), data);
    std::size_t k = 0;
    for (int i = 0; i < kCycles; ++i) {
      const auto t0 = Clock::now();
      controller.update(in[k], data, out);
      const auto t1 = Clock::now();
      benchmark::DoNotOptimize(out.tau.data());
      ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
      if (++k == in.size()) {
        k = 0;
        controller.reset(in.front(), data);
      }
    }
    for (auto& c : clock_ns) {
      const auto t0 = Clock::now();
      benchmark::ClobberMemory();
      const auto t1 = Clock::now();
      c = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
  }
  report(state, ns, clock_ns);
}

void BM_LatencyPlanar(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  const RobotScenario s = bench::paper_task();
  const RobotController c(s, method);
  time_cycles(state, c.method(), bench::recorded_inputs(s, method));
  state.SetLabel(std::string(method_key(method)) + " bare, planar");
}
BENCHMARK(BM_LatencyPlanar)->DenseRange(0, 2)->Iterations(1)->Repetitions(1)->UseManualTime();

void BM_LatencyPanda(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  const RobotScenario s = bench::panda_wall_task(bench::PandaModel::kKdl);
  const RobotController c(s, method);
  time_cycles(state, c.method(), bench::recorded_inputs(s, method));
  state.SetLabel(std::string(method_key(method)) + " bare, Panda (KDL)");
}
BENCHMARK(BM_LatencyPanda)->DenseRange(0, 2)->Iterations(1)->Repetitions(1)->UseManualTime();

}  // namespace
