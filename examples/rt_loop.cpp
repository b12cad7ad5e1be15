// A 1 kHz control loop as a robot PC runs it: its own thread, woken on an absolute
// CLOCK_MONOTONIC schedule (clock_nanosleep, TIMER_ABSTIME), memory locked, SCHED_FIFO where
// the system permits it. Each cycle it reads the "robot" (the built-in plant: the paper's arm
// against the wall, advanced in real time), runs a guarded IM-IC, and applies the torque. At the
// end it reports the loop's timing: how late each wake-up was (the jitter: median, p99, p99.99,
// worst), the controller's share of the period, and the overruns.
//   build/release/examples/rt_loop [seconds, default 5]
// docs/integration.md maps the same loop onto ros2_control, libfranka, UR and KUKA.
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/builtin_plant.hpp"
#include "impctl/sim/robot_scenario.hpp"

namespace {

long long now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

timespec to_timespec(long long ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(ns % 1000000000LL);
  return ts;
}

// the q-quantile of sorted values (nearest rank)
double quantile(const std::vector<long long>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(std::min<double>(static_cast<double>(sorted.size()) - 1.0,
                                                           q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[i]);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace impctl;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 5.0;
  if (!(seconds > 0.0 && seconds <= 3600.0)) {
    std::fprintf(stderr, "rt_loop: seconds = %s: must be a number in (0, 3600]\n", argc > 1 ? argv[1] : "");
    return 2;
  }

  // configure (not real-time): the arm, the controller, the guard, the plant, every buffer
  const RobotScenario s = RobotScenario::paper_nominal();
  const double dt = s.simulation.control_period;  // 1 ms
  const RobotModel& believed = *s.controller_robot_model;  // the paper's arm from its closed forms
  const RobotModel& true_arm = *s.robot_model;
  const TaskAxes axes = TaskAxes::planar_xy();
  const WallSlideTrajectory task = scenario_trajectory(s);
  const ImpedanceModel prediction(s.impedance, dt, IntegrationScheme::kExact);  // Delta t = dt
  const PdInverseDynamicsLoop inner(s.im_loop);
  const InstantaneousModelController im(believed, axes, prediction, task, inner);
  GuardParams limits(believed.joint_count());
  limits.control_period = dt;
  limits.max_torque.setConstant(250.0);
  limits.max_torque_rate.setConstant(1e5);
  if (const ParamErrors errors = limits.validate("guard.", believed.joint_count()); !errors.empty()) {
    for (const auto& e : errors) std::fprintf(stderr, "%s\n", e.message().c_str());
    return 2;
  }
  const GuardedController controller(im, limits);
  const BuiltinPlant plant(true_arm, s.wall, s.simulation.plant_step);
  const auto plant_steps = static_cast<int>(dt / s.simulation.plant_step + 0.5);
  const long cycles = static_cast<long>(seconds / dt + 0.5);

  ControllerData data = controller.make_data();
  ControllerInput in(believed.joint_count(), axes.size());
  ControllerOutput out(believed.joint_count(), axes.size());
  std::unique_ptr<PlantData> pd = plant.make_data();
  PlantState state(true_arm.joint_count());
  plant.reset(start_configuration(s).q, JointVector::Zero(true_arm.joint_count()), *pd);
  // sized before the loop: the loop itself allocates nothing
  std::vector<long long> late(static_cast<std::size_t>(cycles)), work(static_cast<std::size_t>(cycles));
  long overruns = 0, held = 0;
  double force_at_1s = 0.0;  // |F_int| at t = 1 s, inside the wall's first contact phase
  const long one_second = static_cast<long>(1.0 / dt + 0.5);

  std::string memory = "locked (mlockall)", policy;
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  memory = "not locked: a sanitizer build (mlockall would pin its shadow memory)";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
  memory = "not locked: a sanitizer build (mlockall would pin its shadow memory)";
#else
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) memory = std::string("not locked: ") + std::strerror(errno);
#endif
#else
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) memory = std::string("not locked: ") + std::strerror(errno);
#endif

  std::thread loop([&] {
    // SCHED_FIFO where permitted (root, CAP_SYS_NICE or an rtprio limit); say so where not
    sched_param sp{};
    sp.sched_priority = 80;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    policy = rc == 0 ? "SCHED_FIFO, priority 80"
                     : std::string("SCHED_OTHER: SCHED_FIFO not permitted (") + std::strerror(rc) +
                           "); as root, with CAP_SYS_NICE or an rtprio limit (limits.conf) it would be";
    auto sense = [&] {
      plant.sense(*pd, state);
      in.q = state.q;
      in.qdot = state.qdot;
      in.F_int_W = axes.select(state.contact_W);
    };
    sense();
    in.t = 0.0;
    controller.reset(in, data);
    long long deadline = now_ns();
    const auto period_ns = static_cast<long long>(dt * 1e9 + 0.5);
    // the real-time part: no allocation, no I/O, no locks; the clock is read by the loop, the
    // controller gets t from it
    for (long k = 0; k < cycles; ++k) {
      deadline += period_ns;
      const timespec wake = to_timespec(deadline);
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
      }
      const long long woke = now_ns();
      late[static_cast<std::size_t>(k)] = woke - deadline;
      sense();  // the driver's read
      in.t = static_cast<double>(k + 1) * dt;
      const long long start = now_ns();
      controller.update(in, data, out);
      work[static_cast<std::size_t>(k)] = now_ns() - start;
      held += out.guard.holding ? 1 : 0;
      // the "robot" executes the torque until the next cycle (the plant's steps in real time)
      for (int i = 0; i < plant_steps; ++i) {
        if (i > 0) plant.sense(*pd, state);
        plant.advance(out.tau, SpatialVector::Zero(), *pd);
      }
      if (now_ns() > deadline + period_ns) ++overruns;  // the next wake-up is already late
      if (k + 1 == one_second) force_at_1s = state.contact_W.head<3>().norm();
    }
  });
  loop.join();

  std::sort(late.begin(), late.end());
  std::sort(work.begin(), work.end());
  std::printf("rt_loop: %ld cycles of %.3f ms (%.1f s), guarded IM-IC on the paper's arm against the wall\n", cycles,
              1e3 * dt, seconds);
  std::printf("scheduling: %s; memory %s\n", policy.c_str(), memory.c_str());
  std::printf("wake-up latency [us]: median %.1f, p99 %.1f, p99.99 %.1f, worst %.1f\n", 1e-3 * quantile(late, 0.5),
              1e-3 * quantile(late, 0.99), 1e-3 * quantile(late, 0.9999), 1e-3 * static_cast<double>(late.back()));
  std::printf("controller's share of the period: median %.2f %%, worst %.2f %% (%.1f us of %.0f us)\n",
              100.0 * quantile(work, 0.5) / (dt * 1e9), 100.0 * static_cast<double>(work.back()) / (dt * 1e9),
              1e-3 * static_cast<double>(work.back()), dt * 1e6);
  std::printf("overruns (a cycle's work past the next deadline): %ld; guard holding: %ld cycles\n", overruns, held);
  if (cycles >= one_second) {
    // the ideal impedance's steady force against the wall: K_m K_e / (K_m + K_e) times the depth of x_0
    const double km = s.impedance.stiffness(0, 0), ke = s.wall.stiffness;
    const double steady = km * ke / (km + ke) * (s.task.depth);
    std::printf("contact force at t = 1 s: %.1f N (the ideal impedance settles on %.1f N)\n", force_at_1s, steady);
  }
  return 0;
}
