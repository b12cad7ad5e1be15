// The 1-D analysis (issue 14): one closed-loop eigen analysis (compose the closed loop of a
// method at a model error, Eqs. 6-10 and 21-24, and its eigenvalues) per iteration, the errors
// cycled over a seeded grid; and one whole impctl analyze of the paper's example (every method:
// eigenvalues, stable intervals, accuracy) per iteration. tools/bench.sh prints analyses per
// second.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "impctl/analysis1d/analysis.hpp"
#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"

namespace {

using namespace impctl;
using namespace impctl::analysis1d;

void BM_EigenAnalysis1d(benchmark::State& state) {
  const Params p = paper_example();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<ModelErrors> errors(256);
  for (auto& e : errors) e = {u(rng), u(rng), u(rng)};
  std::size_t k = 0;
  for (auto _ : state) {
    for (const Method m : kAllMethods) {
      const EigenAnalysis a = analyze_eigenvalues(compose_closed_loop(p, m, errors[k]));
      benchmark::DoNotOptimize(a.model.first);
    }
    if (++k == errors.size()) k = 0;
  }
  state.counters["analyses"] = benchmark::Counter(3.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EigenAnalysis1d);

void BM_Analyze1d(benchmark::State& state) {
  const AnalysisConfig c;
  for (auto _ : state) {
    const AnalysisReport r = analyze(c);
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_Analyze1d)->Unit(benchmark::kMicrosecond);

}  // namespace
