// The cost of one control cycle: each method bare, and behind the guard (the guard's overhead is
// the ratio of the two, measured in the same run), on the paper's arm (closed forms) and on the
// 7-joint Panda (models/panda.xml through MuJoCo, task x, y, z); and the damped inverse against
// a plain LDLT solve of the same Jacobian. tools/bench.sh prints the ratios.
#include <benchmark/benchmark.h>

#include <vector>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot_files/load_robot.hpp"
#include "impctl/sim/planar_scenario.hpp"

namespace {

using namespace impctl;

// measured states along the paper's nominal run: what a real loop is fed
const std::vector<ControllerInput>& planar_inputs() {
  static const std::vector<ControllerInput> v = [] {
    PlanarScenario s = PlanarScenario::paper_nominal();
    s.simulation.duration = 2.0;
    const auto run = run_planar(s, Method::kDynamicsBased);
    std::vector<ControllerInput> in;
    for (const auto& x : run.samples) {
      ControllerInput i(2, 2);
      i.q = x.q;
      i.qdot = x.qdot;
      i.F_int_W = x.force_measured;
      i.t = x.t;
      in.push_back(i);
    }
    return in;
  }();
  return v;
}

void run_cycles(benchmark::State& state, const ImpedanceController& controller, const std::vector<ControllerInput>& in) {
  ControllerData data = controller.make_data();
  ControllerOutput out = controller.make_output();
  controller.reset(in.front(), data);
  std::size_t k = 0;
  for (auto _ : state) {
    controller.update(in[k], data, out);
    benchmark::DoNotOptimize(out.tau);
    if (++k == in.size()) {  // start over: a new activation
      k = 0;
      controller.reset(in.front(), data);
    }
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

void BM_Cycle(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  PlanarScenario s = PlanarScenario::paper_nominal();
  s.guard_enabled = state.range(1) != 0;
  s.guard = inactive_limits(2);
  const PlanarController c(s, method);
  run_cycles(state, c.controller(), planar_inputs());
  state.SetLabel(std::string(method_key(method)) + (state.range(1) ? " guarded" : " bare"));
}
BENCHMARK(BM_Cycle)->ArgsProduct({{0, 1, 2}, {0, 1}});

// The Panda holding a point with a stiff task-space impedance, fed states near its home pose
void BM_CyclePanda(benchmark::State& state) {
  const auto method = static_cast<Method>(state.range(0));
  robot_files::RobotSource source;
  source.model = IMPCTL_SOURCE_DIR "/models/panda.xml";
  source.site = "panda_link8";
  const auto loaded = robot_files::load_robot(source);
  if (!loaded.ok()) {
    state.SkipWithError(loaded.errors.front().message().c_str());
    return;
  }
  const RobotModel& panda = *loaded.model;
  const TaskAxes axes = TaskAxes::translation();
  JointVector home(7);
  home << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // franka_ros's ready pose [rad]
  RobotData d = panda.make_data();
  panda.compute_kinematics(home, d);
  const ConstantTrajectory hold(axes.select_position(d.X_WE.translation()));
  ImpedanceParams z;
  z.mass = 10.0 * TaskMatrix::Identity(3, 3);
  z.damping = 400.0 * TaskMatrix::Identity(3, 3);
  z.stiffness = 4000.0 * TaskMatrix::Identity(3, 3);
  const ImpedanceModel impedance(z, 1e-3, IntegrationScheme::kExact);
  InnerLoopParams gains;
  gains.p_gain = 400.0 * JointMatrix::Identity(7, 7);
  gains.d_gain = 40.0 * JointMatrix::Identity(7, 7);
  const PdInverseDynamicsLoop loop(gains);
  std::unique_ptr<ImpedanceController> c;
  switch (method) {
    case Method::kDynamicsBased: c = std::make_unique<DynamicsBasedController>(panda, axes, impedance, hold); break;
    case Method::kPositionBased: c = std::make_unique<PositionBasedController>(panda, axes, impedance, hold, loop); break;
    case Method::kInstantaneousModel:
      c = std::make_unique<InstantaneousModelController>(panda, axes, impedance, hold, loop);
      break;
  }
  std::vector<ControllerInput> in;
  for (int k = 0; k < 1000; ++k) {  // a slow sway about home, a small push along x
    ControllerInput i(7, 3);
    for (int j = 0; j < 7; ++j) {
      i.q(j) = home(j) + 0.05 * std::sin(1e-3 * k * (j + 1));
      i.qdot(j) = 0.05 * (j + 1) * std::cos(1e-3 * k * (j + 1));
    }
    i.F_int_W(0) = 5.0 + 0.1 * std::sin(1e-2 * k);  // a live sensor: never the same reading twice (the guard's stuck check)
    i.t = 1e-3 * k;
    in.push_back(i);
  }
  if (state.range(1) != 0) {
    const GuardedController guarded(*c, inactive_limits(7));
    run_cycles(state, guarded, in);
  } else {
    run_cycles(state, *c, in);
  }
  state.SetLabel(std::string(method_key(method)) + (state.range(1) ? " guarded" : " bare") + ", Panda (MuJoCo)");
}
BENCHMARK(BM_CyclePanda)->ArgsProduct({{0, 1, 2}, {0, 1}});

void BM_Inverse(benchmark::State& state) {
  const PlanarTwoLinkModel arm(PlanarScenario::paper_nominal().robot);
  RobotData d = arm.make_data();
  const TaskAxes axes = TaskAxes::planar_xy();
  const auto& in = planar_inputs();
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

BENCHMARK_MAIN();
