// libFuzzer target: one guarded controller (IMPCTL_FUZZ_METHOD 0 DB-IC, 1 PB-IC, 2 IM-IC, fixed
// when compiled, or for the one replay program of the three, the environment's IMPCTL_FUZZ_METHOD,
// db, pb or im: make test's build compiles this file once, not three times) fed
// an arbitrary sequence of measurements, times and resets, on a robot given as a parameter:
// the environment's IMPCTL_FUZZ_ROBOT (a URDF with IMPCTL_FUZZ_TIP, or an MJCF with
// IMPCTL_FUZZ_SITE; its task x, y, z) or, unset, the paper's arm in closed form (the planar
// task's x, y and the nominal scenario's gains). Checked on every output:
//   - the torque is finite, |tau_i| <= max_torque_i, and |tau_i - tau_i(previous)| <=
//     max_torque_rate_i * period (from zero after a reset);
//   - a joint reference is finite and moves at most max_reference_rate_i * period per cycle;
//   - a latched fault holds until reset.
// A violation aborts (a crash for libFuzzer); the sanitizers report the rest.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "fuzz_input.hpp"
#include "impctl/control/db_ic.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot_files/load_robot.hpp"
#include "impctl/sim/robot_scenario.hpp"

namespace {

using namespace impctl;

std::string environment(const char* name);

Method fuzzed_method() {
#ifdef IMPCTL_FUZZ_METHOD
  return fuzzed_method();
#else
  const std::string key = environment("IMPCTL_FUZZ_METHOD");
  for (const Method m : kAllMethods) {
    if (key == method_key(m)) return m;
  }
  std::fprintf(stderr, "impctl fuzz: IMPCTL_FUZZ_METHOD = '%s': expected db, pb or im\n", key.c_str());
  std::exit(2);
#endif
}

const ControllerInput* g_in = nullptr;  // the cycle being checked, for the report
const ControllerOutput* g_out = nullptr;

void print_vector(const char* name, const Eigen::Ref<const Eigen::VectorXd>& v) {
  std::fprintf(stderr, " %s (", name);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::fprintf(stderr, "%s%.17g", i ? ", " : "", v(i));
  std::fprintf(stderr, ")");
}

[[noreturn]] void violated(const char* what, int cycle) {
  std::fprintf(stderr, "impctl fuzz: invariant violated at cycle %d: %s\n", cycle, what);
  if (g_in && g_out) {
    std::fprintf(stderr, "  in: t %.17g", g_in->t);
    print_vector("q", g_in->q);
    print_vector("qdot", g_in->qdot);
    print_vector("F", g_in->F_int_W);
    std::fprintf(stderr, " age %.17g\n  out:", g_in->measurement_age);
    print_vector("tau", g_out->tau);
    print_vector("q_d", g_out->q_d);
    std::fprintf(stderr, " reference %d fault %s holding %d\n", g_out->has_reference ? 1 : 0,
                 fault_name(g_out->guard.fault), g_out->guard.holding ? 1 : 0);
  }
  std::abort();
}

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The robot, its task and a method on it. The paper's arm runs the nominal scenario's
// controller; a robot from a file gets a stiff task-space impedance and inner-loop gains of
// impctl's choosing (M = 10 kg, B = 400 N s/m, K = 4000 N/m; P = 400 1/s^2, D = 40 1/s), at rest
// at the middle of its joint ranges.
struct Fixture {
  RobotScenario scenario = RobotScenario::paper_nominal();
  std::shared_ptr<const RobotModel> robot;
  TaskAxes axes = TaskAxes::planar_xy();
  std::unique_ptr<ConstantTrajectory> hold_task;
  std::unique_ptr<ImpedanceModel> impedance;
  std::unique_ptr<PdInverseDynamicsLoop> loop;
  std::unique_ptr<RobotController> planar;
  std::unique_ptr<ImpedanceController> method;
  GuardParams limits;
  JointVector start;

  Fixture() {
    const std::string model = environment("IMPCTL_FUZZ_ROBOT");
    if (model.empty()) {
      planar = std::make_unique<RobotController>(scenario, fuzzed_method());
      robot = scenario_belief(scenario);
      limits = scenario_guard_params(scenario);
      start = start_configuration(scenario).q;
      return;
    }
    robot_files::RobotSource source;
    source.model = model;
    source.tip = environment("IMPCTL_FUZZ_TIP");
    source.site = environment("IMPCTL_FUZZ_SITE");
    const robot_files::RobotLoadResult loaded = robot_files::load_robot(source, "IMPCTL_FUZZ_");
    if (!loaded.ok()) {
      for (const auto& e : loaded.errors) std::fprintf(stderr, "%s\n", e.message().c_str());
      std::exit(2);
    }
    robot = loaded.model;
    const int n = robot->joint_count();
    axes = n >= 3 ? TaskAxes::translation() : TaskAxes::planar_xy();
    const int m = axes.size();
    start = JointVector::Zero(n);
    for (int i = 0; i < n; ++i) {
      const JointInfo& j = robot->joints()[static_cast<std::size_t>(i)];
      if (std::isfinite(j.position_min) && std::isfinite(j.position_max)) start(i) = 0.5 * (j.position_min + j.position_max);
    }
    RobotData d = robot->make_data();
    robot->compute_kinematics(start, d);
    hold_task = std::make_unique<ConstantTrajectory>(axes.select_position(d.X_WE.translation()));
    ImpedanceParams z;
    z.mass = 10.0 * TaskMatrix::Identity(m, m);
    z.damping = 400.0 * TaskMatrix::Identity(m, m);
    z.stiffness = 4000.0 * TaskMatrix::Identity(m, m);
    limits = GuardParams::for_model(*robot);  // the file's joint ranges and efforts
    impedance = std::make_unique<ImpedanceModel>(z, limits.control_period, IntegrationScheme::kExact);
    InnerLoopParams gains;
    gains.p_gain = 400.0 * JointMatrix::Identity(n, n);
    gains.d_gain = 40.0 * JointMatrix::Identity(n, n);
    loop = std::make_unique<PdInverseDynamicsLoop>(gains);
    switch (fuzzed_method()) {
      case Method::kDynamicsBased:
        method = std::make_unique<DynamicsBasedController>(*robot, axes, *impedance, *hold_task);
        break;
      case Method::kPositionBased:
        method = std::make_unique<PositionBasedController>(*robot, axes, *impedance, *hold_task, *loop);
        break;
      case Method::kInstantaneousModel:
        method = std::make_unique<InstantaneousModelController>(*robot, axes, *impedance, *hold_task, *loop);
        break;
    }
  }
  const ImpedanceController& controller() const { return planar ? planar->method() : *method; }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& fx = fixture();
  const GuardParams& g = fx.limits;
  const double dt = g.control_period;
  const GuardedController guard(fx.controller(), g);
  ControllerData state = guard.make_data();
  fuzz::ByteReader in_bytes(data, size);
  const int n = guard.joint_count(), m = guard.task_size();

  ControllerInput in = guard.make_input();
  in.q = fx.start;
  guard.reset(in, state);
  JointVector last_tau = JointVector::Zero(n);
  JointVector last_q_d = fx.start;
  bool have_q_d = true;
  double t = 0.0;
  ControllerOutput out = guard.make_output();
  for (int cycle = 0; cycle < 4096 && !in_bytes.empty(); ++cycle) {
    const std::uint8_t op = in_bytes.byte();
    // the time: mostly one period on, sometimes none, several, back, or any double
    switch (op % 8) {
      case 0: t = in_bytes.raw_double(); break;
      case 1: t -= dt; break;
      case 2: t += dt * static_cast<double>(in_bytes.byte() % 6); break;
      case 3: t += dt * (1.0 + static_cast<double>(static_cast<std::int8_t>(in_bytes.byte())) / 256.0); break;
      default: t += dt; break;
    }
    in.t = t;
    for (int i = 0; i < n; ++i) in.q(i) = in_bytes.value(fx.start(i), 3.2);  // reaches the stretched and the folded arm
    for (int i = 0; i < n; ++i) in.qdot(i) = in_bytes.value(0.0, 5.0);
    for (int i = 0; i < m; ++i) in.F_int_W(i) = in_bytes.value(i == 0 ? 100.0 : 0.0, 2e4);
    in.measurement_age = (op & 0x40) ? in_bytes.value(0.0, 0.01) : 0.0;

    if ((op & 0x30) == 0x30) {  // activation or recovery
      guard.reset(in, state);
      last_tau.setZero();
      have_q_d = in.q.allFinite();
      if (have_q_d) last_q_d = in.q;
    }
    const Fault before = guard.latched_fault(state);
    guard.update(in, state, out);
    g_in = &in;
    g_out = &out;
    static const bool trace = std::getenv("IMPCTL_FUZZ_TRACE") != nullptr;  // a cycle-by-cycle log
    if (trace) {
      std::fprintf(stderr, "cycle %d op %d: t %.17g", cycle, op, in.t);
      print_vector("q", in.q);
      print_vector("-> q_d", out.q_d);
      std::fprintf(stderr, " ref %d fault %s;", out.has_reference ? 1 : 0, fault_name(out.guard.fault));
      print_vector("last q_d", last_q_d);
      std::fprintf(stderr, " %d\n", have_q_d ? 1 : 0);
    }

    if (!out.tau.allFinite()) violated("non-finite torque", cycle);
    for (int i = 0; i < n; ++i) {
      if (!(std::abs(out.tau(i)) <= g.max_torque(i))) violated("torque limit", cycle);
      if (!(std::abs(out.tau(i) - last_tau(i)) <= g.max_torque_rate(i) * dt)) {  // exact: clamp_to_step
        violated("torque-rate limit", cycle);
      }
    }
    if (out.has_reference) {
      if (!out.q_d.allFinite()) violated("non-finite joint reference", cycle);
      if (have_q_d) {
        for (int i = 0; i < n; ++i) {
          if (!(std::abs(out.q_d(i) - last_q_d(i)) <= g.max_reference_rate(i) * dt)) {
            violated("reference-rate limit", cycle);
          }
        }
      }
      last_q_d = out.q_d;
      have_q_d = true;
    }
    if (before != Fault::kNone && (out.guard.fault != before || !out.guard.holding)) violated("fault not latched", cycle);
    if (out.guard.fault != Fault::kNone && !out.guard.holding) violated("fault without hold", cycle);
    last_tau = out.tau;
  }
  return 0;
}
