// libFuzzer target: one guarded controller (IMPCTL_FUZZ_METHOD 0 DB-IC, 1 PB-IC, 2 IM-IC) fed
// an arbitrary sequence of measurements, times and resets. Checked on every output:
//   - the torque is finite, |tau_i| <= max_torque_i, and |tau_i - tau_i(previous)| <=
//     max_torque_rate_i * period (from zero after a reset);
//   - a joint reference is finite and moves at most max_reference_rate_i * period per cycle;
//   - a latched fault holds until reset.
// A violation aborts (a crash for libFuzzer); the sanitizers report the rest.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "fuzz_input.hpp"
#include "impctl/sim/planar_scenario.hpp"

#ifndef IMPCTL_FUZZ_METHOD
#error "IMPCTL_FUZZ_METHOD must be 0 (DB-IC), 1 (PB-IC) or 2 (IM-IC)"
#endif

namespace {

using namespace impctl;

const ControllerInput<2, 2>* g_in = nullptr;  // the cycle being checked, for the report
const ControllerOutput<2, 2>* g_out = nullptr;

[[noreturn]] void violated(const char* what, int cycle) {
  std::fprintf(stderr, "impctl fuzz: invariant violated at cycle %d: %s\n", cycle, what);
  if (g_in && g_out) {
    std::fprintf(stderr, "  in: t %.17g q (%.17g, %.17g) qdot (%.17g, %.17g) F (%.17g, %.17g) age %.17g\n", g_in->t,
                 g_in->q(0), g_in->q(1), g_in->qdot(0), g_in->qdot(1), g_in->f_int(0), g_in->f_int(1),
                 g_in->measurement_age);
    std::fprintf(stderr, "  out: tau (%.17g, %.17g) q_d (%.17g, %.17g) reference %d fault %s holding %d\n",
                 g_out->tau(0), g_out->tau(1), g_out->q_d(0), g_out->q_d(1), g_out->has_reference ? 1 : 0,
                 fault_name(g_out->guard.fault), g_out->guard.holding ? 1 : 0);
  }
  std::abort();
}

struct Fixture {
  PlanarScenario scenario = PlanarScenario::paper_nominal();
  PlanarController controller{scenario, static_cast<Method>(IMPCTL_FUZZ_METHOD)};
  GuardParams<2> limits = planar_guard_params(scenario);
  Eigen::Vector2d start = planar_start(scenario).q;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Fixture& fx = fixture();
  const GuardParams<2>& g = fx.limits;
  const double dt = g.control_period;
  GuardedController<2, 2> guard(fx.controller.method(), g);
  fuzz::ByteReader in_bytes(data, size);

  ControllerInput<2, 2> in;
  in.q = fx.start;
  guard.reset(in);
  Eigen::Vector2d last_tau = Eigen::Vector2d::Zero();
  Eigen::Vector2d last_q_d = fx.start;
  bool have_q_d = true;
  double t = 0.0;
  ControllerOutput<2, 2> out;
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
    in.q(0) = in_bytes.value(fx.start(0), 3.2);  // reaches the stretched and the folded arm
    in.q(1) = in_bytes.value(fx.start(1), 3.2);
    in.qdot(0) = in_bytes.value(0.0, 5.0);
    in.qdot(1) = in_bytes.value(0.0, 5.0);
    in.f_int(0) = in_bytes.value(100.0, 2e4);
    in.f_int(1) = in_bytes.value(0.0, 2e4);
    in.measurement_age = (op & 0x40) ? in_bytes.value(0.0, 0.01) : 0.0;

    if ((op & 0x30) == 0x30) {  // activation or recovery
      guard.reset(in);
      last_tau.setZero();
      have_q_d = in.q.allFinite();
      if (have_q_d) last_q_d = in.q;
    }
    const Fault before = guard.fault();
    guard.update(in, out);
    g_in = &in;
    g_out = &out;
    static const bool trace = std::getenv("IMPCTL_FUZZ_TRACE") != nullptr;  // a cycle-by-cycle log
    if (trace) {
      std::fprintf(stderr, "cycle %d op %d: t %.17g q (%.17g, %.17g) -> q_d (%.17g, %.17g) ref %d fault %s; last q_d (%.17g, %.17g) %d\n",
                   cycle, op, in.t, in.q(0), in.q(1), out.q_d(0), out.q_d(1), out.has_reference ? 1 : 0,
                   fault_name(out.guard.fault), last_q_d(0), last_q_d(1), have_q_d ? 1 : 0);
    }

    if (!out.tau.allFinite()) violated("non-finite torque", cycle);
    for (int i = 0; i < 2; ++i) {
      if (!(std::abs(out.tau(i)) <= g.max_torque(i))) violated("torque limit", cycle);
      if (!(std::abs(out.tau(i) - last_tau(i)) <= g.max_torque_rate(i) * dt)) {  // exact: clamp_to_step
        violated("torque-rate limit", cycle);
      }
    }
    if (out.has_reference) {
      if (!out.q_d.allFinite()) violated("non-finite joint reference", cycle);
      if (have_q_d) {
        for (int i = 0; i < 2; ++i) {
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
