// The cost of one control cycle against the limit (issue 14): each method's update, bare and
// behind the guard, against the robot-model terms it needs alone (one RobotModel::compute at the
// same measured state), on the paper's planar arm (closed forms) and on the 7-joint Panda wall
// task through each adapter (KDL, MuJoCo). Every input is recorded from a closed-loop run of the
// same task and method. On the planar arm also the floor: DB-IC hand-written for that arm
// (planar_db_ic_floor.hpp) against impctl's DB-IC on the same law (x_0 held); and the damped
// inverse against a plain LDLT solve. tools/bench.sh prints the ratios.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <vector>

#include "bench_scenarios.hpp"
#include "impctl/control/db_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "planar_db_ic_floor.hpp"

namespace {

using namespace impctl;
using bench::PandaModel;

// the recorded inputs of each task and method, made once (the first benchmark that needs them)
const std::vector<ControllerInput>& planar_inputs(Method method) {
  static std::map<Method, std::vector<ControllerInput>> cache;
  auto it = cache.find(method);
  if (it == cache.end()) it = cache.emplace(method, bench::recorded_inputs(bench::paper_task(), method)).first;
  return it->second;
}

const std::vector<ControllerInput>& panda_inputs(PandaModel model, Method method) {
  static std::map<std::pair<PandaModel, Method>, std::vector<ControllerInput>> cache;
  auto it = cache.find({model, method});
  if (it == cache.end()) {
    it = cache.emplace(std::pair{model, method}, bench::recorded_inputs(bench::panda_wall_task(model), method)).first;
  }
  return it->second;
}

void run_cycles(benchmark::State& state, const ImpedanceController& controller, const std::vector<ControllerInput>& in) {
  ControllerData data = controller.make_data();
  ControllerOutput out = controller.make_output();
  controller.reset(in.front(), data);
  std::size_t k = 0;
  for (auto _ : state) {
    controller.update(in[k], data, out);
    benchmark::DoNotOptimize(out.tau.data());
    if (++k == in.size()) {  // start over: a new activation
      k = 0;
      controller.reset(in.front(), data);
    }
  }
}

// the terms alone: one compute (pose, J, Jdot qdot, H, h) at each recorded state
void run_computes(benchmark::State& state, const RobotModel& model, const std::vector<ControllerInput>& in) {
  RobotData d = model.make_data();
  std::size_t k = 0;
  for (auto _ : state) {
    model.compute(in[k].q, in[k].qdot, d);
    benchmark::DoNotOptimize(d.H.data());
    if (++k == in.size()) k = 0;
  }
}

// limits that never act: the checks' cost, not a changed path
GuardParams inactive_limits(int joints) {
  GuardParams g(joints);
  g.max_torque.setConstant(1e6);
  g.max_torque_rate.setConstant(1e9);
  g.max_reference_rate.setConstant(1e6);
  return g;
}

// ---- the planar arm: the paper's task, its controllers as the scenario makes them

void BM_Cycle(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  RobotScenario s = bench::paper_task();
  s.guard_enabled = state.range(1) != 0;
  s.guard = inactive_limits(2);
  const RobotController c(s, method);
  run_cycles(state, c.controller(), planar_inputs(method));
  state.SetLabel(std::string(method_key(method)) + (state.range(1) ? " guarded" : " bare"));
}
BENCHMARK(BM_Cycle)->ArgsProduct({{0, 1, 2}, {0, 1}});

void BM_PlanarCompute(benchmark::State& state) {
  const RobotScenario s = bench::paper_task();
  const PlanarTwoLinkModel arm(*two_link_params(s.robot_model.get()));
  run_computes(state, arm, planar_inputs(Method::kDynamicsBased));
}
BENCHMARK(BM_PlanarCompute);

// impctl's DB-IC on the floor's law (x_0 held) against the floor, on the same inputs
struct HeldTask {
  RobotScenario s = bench::paper_task();
  PlanarTwoLinkModel arm{*two_link_params(s.robot_model.get())};
  TaskAxes axes = TaskAxes::planar_xy();
  Eigen::Vector2d x0{0.55, 0.1};  // [m], beyond the wall at x = 0.5 m
  ImpedanceModel impedance{s.impedance, s.simulation.control_period, IntegrationScheme::kExact};
  ConstantTrajectory hold{TaskVector(x0)};
};

void BM_PlanarDbHeld(benchmark::State& state) {
  const HeldTask t;
  const DynamicsBasedController db(t.arm, t.axes, t.impedance, t.hold);
  run_cycles(state, db, planar_inputs(Method::kDynamicsBased));
}
BENCHMARK(BM_PlanarDbHeld);

void BM_PlanarDbFloor(benchmark::State& state) {
  const HeldTask t;
  const bench::PlanarDbIcFloor floor(*two_link_params(t.s.robot_model.get()), t.s.impedance.mass, t.s.impedance.damping,
                                     t.s.impedance.stiffness, t.x0);
  const auto& in = planar_inputs(Method::kDynamicsBased);
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Vector2d tau = floor.torque(in[k].q.head<2>(), in[k].qdot.head<2>(), in[k].F_int_W.head<2>());
    benchmark::DoNotOptimize(tau.data());
    if (++k == in.size()) k = 0;
  }
}
BENCHMARK(BM_PlanarDbFloor);

// ---- the Panda wall task (6-D pose, DB-IC's posture in the null space, PB-IC's and IM-IC's IK)

void BM_CyclePanda(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  const auto model = static_cast<PandaModel>(state.range(2));
  RobotScenario s = bench::panda_wall_task(model);
  s.guard_enabled = state.range(1) != 0;
  s.guard = inactive_limits(s.joint_count());
  const RobotController c(s, method);
  run_cycles(state, c.controller(), panda_inputs(model, method));
  state.SetLabel(std::string(method_key(method)) + (state.range(1) ? " guarded" : " bare") + ", Panda (" +
                 bench::panda_model_name(model) + ")");
}
BENCHMARK(BM_CyclePanda)->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1}});

void BM_PandaCompute(benchmark::State& state) {
  const auto model = static_cast<PandaModel>(state.range(0));
  const RobotScenario s = bench::panda_wall_task(model);
  run_computes(state, *scenario_belief(s), panda_inputs(model, Method::kDynamicsBased));
  state.SetLabel(bench::panda_model_name(model));
}
BENCHMARK(BM_PandaCompute)->Arg(0)->Arg(1);

void BM_Inverse(benchmark::State& state) {
  const PlanarTwoLinkModel arm(PlanarTwoLinkParams{});
  RobotData d = arm.make_data();
  const TaskAxes axes = TaskAxes::planar_xy();
  const auto& in = planar_inputs(Method::kDynamicsBased);
  const JacobianDamping rule;
  const TaskVector v = Eigen::Vector2d(0.1, 0.2);
  std::size_t k = 0;
  for (auto _ : state) {
    arm.compute_kinematics(in[k].q, d);
    const TaskJacobian j = axes.select_rows(d.J_WE);
    if (state.range(0) == 0) {
      // baseline: J^T (J J^T)^-1 v by one LDLT, no conditioning
      const TaskMatrix jjt = j * j.transpose();
      benchmark::DoNotOptimize(JointVector(j.transpose() * jjt.ldlt().solve(v)));
    } else {
      const DampedInverse inv(j, rule);
      benchmark::DoNotOptimize(inv.solve(v));
    }
    if (++k == in.size()) k = 0;
  }
  state.SetLabel(state.range(0) == 0 ? "plain LDLT" : "damped (rule)");
}
BENCHMARK(BM_Inverse)->Arg(0)->Arg(1);

}  // namespace

// the run's context in the JSON (tools/bench.sh prints it): the compiler and the build type
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("compiler", IMPCTL_COMPILER);
  benchmark::AddCustomContext("build_type", IMPCTL_BUILD_TYPE);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
