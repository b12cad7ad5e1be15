// The real-time path allocates nothing: every controller's update() and reset(), the guards'
// fault path and the robot models' computations run inside a scope that counts every heap
// allocation. A separate executable, so that its allocator replacements stay out of the other
// tests.
//
// Two nets:
//   1. Every allocation function. Without sanitizers this executable defines malloc, calloc,
//      realloc, posix_memalign, aligned_alloc, memalign and free (forwarding to glibc's
//      __libc_* entry points) and every replaceable operator new and delete, each new routed
//      through the counting malloc or aligned_alloc. Under AddressSanitizer, whose allocator
//      must stay in charge, its malloc hook (__sanitizer_install_malloc_and_free_hooks) sees
//      every allocation of either kind instead.
//   2. Eigen's own check: EIGEN_RUNTIME_NO_MALLOC with malloc disallowed in the scope, and
//      eigen_assert defined to count a refusal instead of aborting (it is compiled out in
//      Release otherwise). This covers the Eigen code instantiated in this file.
// Each net is shown to catch a deliberate allocation (the first tests below).
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace impctl_test {
inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_eigen_refusals{0};
inline void note_allocation() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace impctl_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                                   \
  do {                                                                    \
    if (!static_cast<bool>(x)) ::impctl_test::g_eigen_refusals.fetch_add(1); \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "impctl/control/db_ic.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/scaled_dynamics.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/robot/linear_axis.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "impctl/sim/robot_scenario.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define IMPCTL_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IMPCTL_TEST_ASAN 1
#endif
#endif

#if defined(IMPCTL_TEST_ASAN)
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_hook(const volatile void*, std::size_t) { impctl_test::note_allocation(); }
void free_hook(const volatile void*) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_hook, free_hook);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  impctl_test::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  impctl_test::note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  impctl_test::note_allocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  impctl_test::note_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  impctl_test::note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  impctl_test::note_allocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}  // extern "C"

// every replaceable allocation function, through the counting malloc / aligned_alloc
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"  // malloc paired with free by design
#endif
namespace {
void* plain_new(std::size_t size) {
  if (void* p = malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* aligned_new(std::size_t size, std::align_val_t al) {
  const auto a = static_cast<std::size_t>(al);
  if (void* p = aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t size) { return plain_new(size); }
void* operator new[](std::size_t size) { return plain_new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return malloc(size == 0 ? 1 : size); }
void* operator new(std::size_t size, std::align_val_t al) { return aligned_new(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return aligned_new(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  const auto a = static_cast<std::size_t>(al);
  return aligned_alloc(a, (size + a - 1) / a * a);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& nt) noexcept {
  return operator new(size, al, nt);
}
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { free(p); }
#endif

namespace impctl {
namespace {

/// Counts allocations (net 1) and Eigen's refusals (net 2) while alive.
class CountAllocations {
 public:
  CountAllocations() {
    impctl_test::g_allocations = 0;
    impctl_test::g_eigen_refusals = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    impctl_test::g_counting = true;
  }
  ~CountAllocations() {
    impctl_test::g_counting = false;
    Eigen::internal::set_is_malloc_allowed(true);
  }
  long count() const { return impctl_test::g_allocations.load(); }
  long eigen_refusals() const { return impctl_test::g_eigen_refusals.load(); }
};

// keeps a pointer alive as far as the optimiser knows, so that no allocation is elided
void keep(void* p) { asm volatile("" : : "g"(p) : "memory"); }

template <typename Allocate, typename Release>
long allocations_of(Allocate allocate, Release release) {
  long seen = 0;
  void* p = nullptr;
  {
    CountAllocations scope;
    p = allocate();
    keep(p);
    seen = scope.count();
  }
  release(p);
  return seen;
}

TEST(NoAllocation, TheCounterSeesEveryAllocationFunction) {
  EXPECT_GE(allocations_of([] { return std::malloc(24); }, [](void* p) { std::free(p); }), 1) << "malloc";
  EXPECT_GE(allocations_of([] { return std::calloc(3, 8); }, [](void* p) { std::free(p); }), 1) << "calloc";
  EXPECT_GE(allocations_of([] { return std::realloc(nullptr, 40); }, [](void* p) { std::free(p); }), 1) << "realloc";
  EXPECT_GE(allocations_of([] { return std::aligned_alloc(64, 128); }, [](void* p) { std::free(p); }), 1)
      << "aligned_alloc";
  EXPECT_GE(allocations_of(
                [] {
                  void* p = nullptr;
                  return posix_memalign(&p, 64, 100) == 0 ? p : nullptr;
                },
                [](void* p) { std::free(p); }),
            1)
      << "posix_memalign";
  EXPECT_GE(allocations_of([] { return static_cast<void*>(new double(1.0)); },
                           [](void* p) { delete static_cast<double*>(p); }),
            1)
      << "operator new";
  EXPECT_GE(allocations_of([] { return static_cast<void*>(new double[7]); },
                           [](void* p) { delete[] static_cast<double*>(p); }),
            1)
      << "operator new[]";
  EXPECT_GE(allocations_of([] { return static_cast<void*>(new (std::nothrow) double(2.0)); },
                           [](void* p) { delete static_cast<double*>(p); }),
            1)
      << "nothrow operator new";
  EXPECT_GE(allocations_of([] { return ::operator new(100, std::align_val_t(64)); },
                           [](void* p) { ::operator delete(p, std::align_val_t(64)); }),
            1)
      << "aligned operator new";
  EXPECT_GE(allocations_of([] { return ::operator new[](100, std::align_val_t(128), std::nothrow); },
                           [](void* p) { ::operator delete[](p, std::align_val_t(128)); }),
            1)
      << "aligned nothrow operator new[]";
  EXPECT_GE(allocations_of([] { return static_cast<void*>(new std::vector<double>(100)); },
                           [](void* p) { delete static_cast<std::vector<double>*>(p); }),
            2)
      << "a vector";
}

TEST(NoAllocation, ADynamicSizeEigenTemporaryIsReportedByBothNets) {
  double sum = 0.0;
  long count = 0, refusals = 0;
  Eigen::MatrixXd a = Eigen::MatrixXd::Constant(6, 6, 0.5);  // made outside the scope
  {
    CountAllocations scope;
    const Eigen::MatrixXd product = a * a;  // a dynamic-size temporary in the real-time scope
    keep(const_cast<double*>(product.data()));
    sum = product.sum();
    count = scope.count();
    refusals = scope.eigen_refusals();
  }
  EXPECT_DOUBLE_EQ(sum, 36.0 * 6 * 0.25);
  EXPECT_GE(count, 1);
  EXPECT_GE(refusals, 1);
  // and fixed-size Eigen arithmetic is seen by neither
  {
    CountAllocations scope;
    Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Constant(0.5);
    const Eigen::Matrix<double, 6, 6> g = f * f;
    sum = g.sum();
    EXPECT_EQ(scope.count(), 0);
    EXPECT_EQ(scope.eigen_refusals(), 0);
  }
}

// The three methods and their guards on any robot: `c` is made (and its data, input and
// output) outside the counting scope; reset() and `cycles` updates inside it, `perturb` setting
// the measurement, and for a guard one NaN reading halfway (its fault path; a bare method would
// carry the NaN on).
template <typename Perturb>
void expect_no_allocation(const ImpedanceController& c, ControllerInput in, int cycles, Perturb perturb,
                          const std::string& what) {
  const bool guarded = dynamic_cast<const GuardedController*>(&c) != nullptr;
  ControllerData data = c.make_data();
  ControllerOutput out = c.make_output();
  {
    CountAllocations scope;
    c.reset(in, data);
    for (int k = 0; k < cycles; ++k) {
      in.t = 1e-3 * k;
      perturb(k, in);
      if (guarded && k == cycles / 2) in.q(0) = std::nan("");
      c.update(in, data, out);
    }
    EXPECT_EQ(scope.count(), 0) << what;
    EXPECT_EQ(scope.eigen_refusals(), 0) << what;
  }
  EXPECT_TRUE(out.tau.allFinite()) << what;
}

// the methods, bare and guarded, on `robot` with task `axes`, regulating to x_0 with an
// impedance of impctl's choosing; `perturb` varies the measurement per cycle
template <typename Perturb>
void expect_methods_allocate_nothing(const RobotModel& robot, const TaskAxes& axes, const ControllerInput& in,
                                     double dt, Perturb perturb) {
  const int n = robot.joint_count(), m = axes.size();
  RobotData d = robot.make_data();
  robot.compute_kinematics(in.q, d);
  const ConstantTrajectory hold(axes.coordinates(d.X_WE));
  ImpedanceParams z;
  z.mass = 10.0 * TaskMatrix::Identity(m, m);
  z.damping = 400.0 * TaskMatrix::Identity(m, m);
  z.stiffness = 4000.0 * TaskMatrix::Identity(m, m);
  const ImpedanceModel model(z, dt, IntegrationScheme::kExact, axes);
  InnerLoopParams gains;
  gains.p_gain = 400.0 * JointMatrix::Identity(n, n);
  gains.d_gain = 40.0 * JointMatrix::Identity(n, n);
  const PdInverseDynamicsLoop loop(gains);
  const DynamicsBasedController db(robot, axes, model, hold);
  const PositionBasedController pb(robot, axes, model, hold, loop);
  const InstantaneousModelController im(robot, axes, model, hold, loop);
  GuardParams limits(n);
  limits.control_period = dt;
  const GuardedController guarded_db(db, limits), guarded_pb(pb, limits), guarded_im(im, limits);
  const ImpedanceController* controllers[] = {&db, &pb, &im, &guarded_db, &guarded_pb, &guarded_im};
  for (std::size_t i = 0; i < 6; ++i) {
    expect_no_allocation(*controllers[i], in, 1000, perturb,
                         std::string(method_name(controllers[i]->method())) + (i >= 3 ? " guarded" : "") + " on " +
                             robot.source());
  }
}

TEST(NoAllocation, ControllerUpdates) {
  const RobotScenario s = RobotScenario::paper_nominal();
  const RobotController db(s, Method::kDynamicsBased), pb(s, Method::kPositionBased), im(s, Method::kInstantaneousModel);
  RobotScenario guarded = s;
  guarded.guard_enabled = true;
  const RobotController gdb(guarded, Method::kDynamicsBased), gpb(guarded, Method::kPositionBased),
      gim(guarded, Method::kInstantaneousModel);
  const RobotController* controllers[] = {&db, &pb, &im, &gdb, &gpb, &gim};
  ControllerInput in(2, 2);
  in.q = Eigen::Vector2d(0.3, 1.4);
  in.qdot = Eigen::Vector2d(0.5, -0.8);
  in.F_int_W = Eigen::Vector2d(40.0, 0.0);
  for (const auto* c : controllers) {
    expect_no_allocation(c->controller(), in, 1000,
                         [](int k, ControllerInput& x) {
                           x.q(0) = 0.3;
                           x.q(1) = k == 700 ? 0.0 : 1.4;  // a singular pose: the damped inverse's path
                         },
                         std::string(method_name(c->controller().method())));
  }
}

TEST(NoAllocation, OneJointControllersAndRobotModels) {
  const LinearAxis axis({7.5, 1400.0, 3500.0});
  const TaskAxes x = TaskAxes::parse("x").value();
  ControllerInput in(1, 1);
  in.F_int_W(0) = 2.0;
  expect_methods_allocate_nothing(axis, x, in, 1e-2, [](int k, ControllerInput& i) { i.q(0) = 1e-4 * k; });
  const PlanarTwoLink arm(PlanarTwoLinkParams{});
  const PlanarTwoLinkModel model(PlanarTwoLinkParams{});
  RobotData scratch = model.make_data();
  Eigen::Vector2d sink = Eigen::Vector2d::Zero();
  double residual = 0.0;
  CountAllocations scope;
  for (int k = 0; k < 100; ++k) {  // the closed forms, and the inverse kinematics
    const Eigen::Vector2d q(0.1 * k, 1.0 + 0.01 * k), qdot(0.3, -0.2);
    sink += arm.forward_kinematics(q) + arm.jacobian(q) * qdot + arm.jacobian_dot_qdot(q, qdot) +
            arm.inertia(q) * qdot + arm.bias(q, qdot) + arm.inverse_kinematics_near(Eigen::Vector2d(0.5, 0.1), q).q;
    residual += inverse_kinematics_dls(model, TaskAxes::planar_xy(), Eigen::Vector2d(0.5, 0.1), q, DlsSettings{}, scratch)
                    .residual;
  }
  EXPECT_EQ(scope.count(), 0);
  EXPECT_EQ(scope.eigen_refusals(), 0);
  EXPECT_TRUE(sink.allFinite() && std::isfinite(residual));
}

// The run-time-sized models: compute and compute_kinematics of the closed forms, KDL and MuJoCo
// (the 7-joint Panda for both), and the task-space inertia, after make_data() and nothing else
TEST(NoAllocation, RobotModelComputations) {
  const std::string models = std::string(IMPCTL_SOURCE_DIR) + "/models/";
  kdl::KdlLoadOptions k;
  k.tip_link = "panda_link8";
  auto kdl_panda = kdl::load_urdf(models + "panda.urdf", k);
  mujoco::MujocoLoadOptions m;
  m.site = "panda_link8";
  auto mujoco_panda = mujoco::load_mjcf(models + "panda.xml", m);
  ASSERT_TRUE(kdl_panda.ok() && mujoco_panda.ok());
  const PlanarTwoLinkModel arm(PlanarTwoLinkParams{});
  const RobotModel* robots[] = {&arm, kdl_panda.model.get(), mujoco_panda.model.get()};
  std::vector<RobotData> datas;
  for (const RobotModel* r : robots) datas.push_back(r->make_data());
  double sink = 0.0;
  CountAllocations scope;
  for (std::size_t i = 0; i < 3; ++i) {
    const RobotModel& robot = *robots[i];
    RobotData& d = datas[i];
    const int n = robot.joint_count();
    for (int k = 0; k < 50; ++k) {
      // away from the stretched-out singularity of q = 0, where Lambda is unbounded
      const JointVector q = JointVector::Constant(n, 0.4 + 0.01 * k), qdot = JointVector::Constant(n, 0.3);
      robot.compute(q, qdot, d);
      robot.compute_kinematics(q, d);
      sink += d.H.sum() + d.h.sum() + d.J_WE.sum() + d.Jdot_qdot_WE.sum() + d.X_WE.translation().sum();
      sink += task_space_inertia(d, n >= 3 ? TaskAxes::translation() : TaskAxes::planar_xy()).lambda.sum();
    }
  }
  EXPECT_EQ(scope.count(), 0);
  EXPECT_EQ(scope.eigen_refusals(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// The three methods, bare and guarded, on the two-link arm from its URDF (KDL) and its MJCF
// (MuJoCo): the scenario's robot.model path
TEST(NoAllocation, ControllersOnAnArmFromAFile) {
  const std::string models = std::string(IMPCTL_SOURCE_DIR) + "/models/";
  kdl::KdlLoadOptions k;
  k.tip_link = "tip";
  mujoco::MujocoLoadOptions m;
  m.site = "tip";
  std::shared_ptr<const RobotModel> files[] = {kdl::load_urdf(models + "two_link.urdf", k).model,
                                               mujoco::load_mjcf(models + "two_link.xml", m).model};
  for (const auto& file : files) {
    ASSERT_TRUE(file);
    RobotScenario s = RobotScenario::paper_nominal();
    s.robot_model = s.controller_robot_model = file;
    for (const bool guarded : {false, true}) {
      s.guard_enabled = guarded;
      for (const Method method : {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel}) {
        const RobotController c(s, method);
        ControllerInput in(2, 2);
        in.q = Eigen::Vector2d(0.3, 1.4);
        in.qdot = Eigen::Vector2d(0.5, -0.8);
        in.F_int_W = Eigen::Vector2d(40.0, 0.0);
        expect_no_allocation(c.controller(), in, 200,
                             [](int cycle, ControllerInput& x) {
                               x.q(0) = 0.3;
                               x.q(1) = cycle == 150 ? 0.0 : 1.4 + 1e-4 * cycle;  // a singular pose among them
                             },
                             std::string(method_name(method)) + (guarded ? " guarded" : "") + " on " + file->source());
      }
    }
  }
}

// Every method, bare and guarded, on the 7-joint Panda through KDL and through MuJoCo, the task
// x, y, z: the 7-DOF case
TEST(NoAllocation, ControllersOnThePanda) {
  const std::string models = std::string(IMPCTL_SOURCE_DIR) + "/models/";
  kdl::KdlLoadOptions k;
  k.tip_link = "panda_link8";
  mujoco::MujocoLoadOptions m;
  m.site = "panda_link8";
  const auto kdl_panda = kdl::load_urdf(models + "panda.urdf", k);
  const auto mujoco_panda = mujoco::load_mjcf(models + "panda.xml", m);
  ASSERT_TRUE(kdl_panda.ok() && mujoco_panda.ok());
  ControllerInput in(7, 3);
  in.q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // franka_ros's ready pose [rad]
  in.F_int_W << 5.0, 0.0, -2.0;
  const JointVector home = in.q;
  const auto sway = [home](int cycle, ControllerInput& x) {
    for (int j = 0; j < 7; ++j) x.q(j) = home(j) + 0.05 * std::sin(1e-2 * cycle * (j + 1));
    x.qdot.setConstant(0.1);
  };
  expect_methods_allocate_nothing(*kdl_panda.model, TaskAxes::translation(), in, 1e-3, sway);
  expect_methods_allocate_nothing(*mujoco_panda.model, TaskAxes::translation(), in, 1e-3, sway);
  // in 6-D (the orientation on SO(3), a wrench), and with a tool on the flange (a payload
  // around the KDL model: its compute() calls the base's)
  ControllerInput in6(7, 6);
  in6.q = home;
  in6.F_int_W << 5.0, 0.0, -2.0, 0.3, -0.2, 0.1;
  expect_methods_allocate_nothing(*mujoco_panda.model, TaskAxes::all(), in6, 1e-3, sway);
  PayloadParams tool;
  tool.mass = 1.0;
  tool.com_E = Eigen::Vector3d(0.0, 0.0, 0.05);
  tool.inertia_E = 0.002 * Eigen::Matrix3d::Identity();
  const RobotWithPayload tooled(std::shared_ptr<const RobotModel>(kdl_panda.model.get(), [](const RobotModel*) {}), tool);
  expect_methods_allocate_nothing(tooled, TaskAxes::all(), in6, 1e-3, sway);
  // and believed heavier than it is (controller_model.mass_scale: compute() scales in place)
  const RobotWithScaledDynamics heavier(std::shared_ptr<const RobotModel>(&tooled, [](const RobotModel*) {}), 1.5);
  expect_methods_allocate_nothing(heavier, TaskAxes::all(), in6, 1e-3, sway);
  const RobotWithScaledDynamics inertial(std::shared_ptr<const RobotModel>(&tooled, [](const RobotModel*) {}), 1.5,
                                         RobotWithScaledDynamics::Terms::kInertial);
  expect_methods_allocate_nothing(inertial, TaskAxes::all(), in6, 1e-3, sway);
}

}  // namespace
}  // namespace impctl
