// The cost of one control cycle: each method bare, and behind the guard (the guard's overhead is
// the ratio of the two, measured in the same run); and the damped inverse against a plain LDLT
// solve of the same Jacobian. tools/bench.sh prints the ratios.
#include <benchmark/benchmark.h>

#include <vector>

#include "impctl/sim/planar_scenario.hpp"

namespace {

using namespace impctl;

// measured states along the paper's nominal run: what a real loop is fed
const std::vector<ControllerInput<2, 2>>& inputs() {
  static const std::vector<ControllerInput<2, 2>> v = [] {
    PlanarScenario s = PlanarScenario::paper_nominal();
    s.simulation.duration = 2.0;
    const auto run = run_planar(s, Method::kDynamicsBased);
    std::vector<ControllerInput<2, 2>> in;
    for (const auto& x : run.samples) {
      ControllerInput<2, 2> i;
      i.q = x.q;
      i.qdot = x.qdot;
      i.f_int = x.force_measured;
      i.t = x.t;
      in.push_back(i);
    }
    return in;
  }();
  return v;
}

void cycle(benchmark::State& state, Method method, bool guarded) {
  PlanarScenario s = PlanarScenario::paper_nominal();
  s.guard_enabled = guarded;
  s.guard.max_torque.setConstant(1e6);  // limits that never act: the checks' cost, not a changed path
  s.guard.max_torque_rate.setConstant(1e9);
  s.guard.max_reference_rate.setConstant(1e6);
  PlanarController c(s, method);
  ImpedanceController<2, 2>& controller = c.controller();
  const auto& in = inputs();
  ControllerOutput<2, 2> out;
  controller.reset(in.front());
  std::size_t k = 0;
  for (auto _ : state) {
    controller.update(in[k], out);
    benchmark::DoNotOptimize(out.tau);
    if (++k == in.size()) {  // start over: a new activation
      k = 0;
      controller.reset(in.front());
    }
  }
}

void BM_Cycle(benchmark::State& state) {
  cycle(state, static_cast<Method>(state.range(0)), state.range(1) != 0);
  state.SetLabel(std::string(method_key(static_cast<Method>(state.range(0)))) + (state.range(1) ? " guarded" : " bare"));
}
BENCHMARK(BM_Cycle)->ArgsProduct({{0, 1, 2}, {0, 1}});

void BM_Inverse(benchmark::State& state) {
  const PlanarTwoLink arm(PlanarScenario::paper_nominal().robot);
  const auto& in = inputs();
  const JacobianDamping rule;
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Matrix2d j = arm.jacobian(in[k].q);
    const Eigen::Vector2d v(0.1, 0.2);
    if (state.range(0) == 0) {
      // baseline: J^T (J J^T)^-1 v by one LDLT, no conditioning
      const Eigen::Matrix2d jjt = j * j.transpose();
      benchmark::DoNotOptimize(Eigen::Vector2d(j.transpose() * jjt.ldlt().solve(v)));
    } else {
      const DampedInverse<2, 2> inv(j, rule);
      benchmark::DoNotOptimize(inv.solve(v));
    }
    if (++k == in.size()) k = 0;
  }
  state.SetLabel(state.range(0) == 0 ? "plain LDLT" : "damped (rule)");
}
BENCHMARK(BM_Inverse)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
