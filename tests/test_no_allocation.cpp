// The real-time path allocates nothing: every controller's update() (and reset()) runs with a
// global operator new that counts. A separate executable, so that the counting new stays out
// of the other tests.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/sim/planar_scenario.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// The replacements below pair malloc with free by design; GCC sees the inlined operator new's
// malloc meet a delete expression and warns of a mismatch that is not there.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  if (g_counting.load()) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace impctl {
namespace {

class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  // the guard itself works: a vector allocates
  long seen = 0;
  {
    CountAllocations guard;
    std::vector<double> v(100);
    v[0] = 1.0;
    seen = guard.count();
  }
  EXPECT_GE(seen, 1);
}

TEST(NoAllocation, ControllerUpdates) {
  const PlanarScenario s = PlanarScenario::paper_nominal();
  const PlanarTwoLink arm(s.robot);
  const ContactTaskTrajectory trajectory(s.task);
  const ImpedanceModel<2> model(s.impedance, 1e-3, IntegrationScheme::kExact);
  DynamicsBasedController<2, 2> db(arm, model, trajectory);
  const PdInverseDynamicsLoop<2, 2> pb_loop(s.pb_loop), im_loop(s.im_loop);
  PositionBasedController<2, 2> pb(arm, model, trajectory, pb_loop);
  InstantaneousModelController<2, 2> im(arm, model, trajectory, im_loop);
  GuardedController<2, 2> guarded_db(db, GuardParams<2>{}), guarded_pb(pb, GuardParams<2>{}),
      guarded_im(im, GuardParams<2>{});
  ImpedanceController<2, 2>* controllers[] = {&db, &pb, &im, &guarded_db, &guarded_pb, &guarded_im};

  ControllerInput<2, 2> in;
  in.q = Eigen::Vector2d(0.3, 1.4);
  in.qdot = Eigen::Vector2d(0.5, -0.8);
  in.f_int = Eigen::Vector2d(40.0, 0.0);
  ControllerOutput<2, 2> out;
  for (auto* c : controllers) {
    CountAllocations guard;
    c->reset(in);
    for (int k = 0; k < 1000; ++k) {
      in.t = 1e-3 * k;
      in.q(0) = k == 500 ? std::nan("") : 0.3;  // one bad reading: the guards' fault path too
      c->update(in, out);
    }
    in.q(0) = 0.3;
    EXPECT_EQ(guard.count(), 0) << method_name(c->method());
    EXPECT_TRUE(out.tau.allFinite());
  }
}

}  // namespace
}  // namespace impctl
