// The three controllers: torques by hand, closed-loop behaviour against the ideal impedance,
// the steady contact force against its closed form, and the sign convention.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/sim/robot_scenario.hpp"
#include "two_link_arms.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// The controllers run on the arm as a RobotModel; the hand calculations use the closed forms
// directly (PlanarTwoLink), and the analytic inverse kinematics where the controllers iterate.
struct Fixture {
  RobotScenario s = RobotScenario::paper_nominal();
  PlanarTwoLink arm{test::true_arm(s)};
  PlanarTwoLinkModel model{test::true_arm(s)};
  TaskAxes axes = TaskAxes::planar_xy();
  WallSlideTrajectory trajectory = scenario_trajectory(s);
  ControllerInput in{2, 2};
  Fixture() {
    in.q = Vec2(0.3, 1.4);
    in.qdot = Vec2(0.5, -0.8);
    in.F_int_W = Vec2(40.0, -7.0);
    in.t = 0.7;  // inside phase: x_0 = (x_inside, y_low + speed (0.7 - 0.1))
  }
  void x0_at(double t, Vec2& x0, Vec2& xd0) const {
    TaskVector a, b;
    trajectory.sample(t, a, b);
    x0 = a;
    xd0 = b;
  }
  // one cycle of `c` from a fresh data, reset at `start`
  ControllerOutput cycle(const ImpedanceController& c, const ControllerInput& start) const {
    ControllerData data = c.make_data();
    ControllerOutput out = c.make_output();
    c.reset(start, data);
    c.update(in, data, out);
    return out;
  }
  ControllerOutput cycle(const ImpedanceController& c) const { return cycle(c, in); }
};

// Everything below is Eq. 3 / 5 / 19 / 20 written out with exact inverses (J.inverse(),
// M.inverse()), independently of the library's damped solves.
TEST(Controllers, DynamicsBasedTorqueByHand) {
  Fixture f;
  const ImpedanceModel model(f.s.impedance, 1e-3, IntegrationScheme::kExact);
  const DynamicsBasedController db(f.model, f.axes, model, f.trajectory);
  const ControllerOutput out = f.cycle(db);

  Vec2 x0, xd0;
  f.x0_at(f.in.t, x0, xd0);
  const Mat2 j = f.arm.jacobian(f.in.q);
  const Mat2 m = f.s.impedance.mass, b = f.s.impedance.damping, k = f.s.impedance.stiffness;
  const Vec2 xddot = m.inverse() * (k * (x0 - f.arm.forward_kinematics(f.in.q)) + b * (xd0 - j * f.in.qdot) - f.in.F_int_W);
  const Vec2 tau = j.transpose() * f.in.F_int_W + f.arm.bias(f.in.q, f.in.qdot) +
                   f.arm.inertia(f.in.q) * j.inverse() * (xddot - f.arm.jacobian_dot_qdot(f.in.q, f.in.qdot));
  EXPECT_LT((out.tau - tau).norm(), test::kHandLawRelTol * tau.norm()) << out.tau.transpose() << " vs " << tau.transpose();
  EXPECT_FALSE(out.has_reference);
}

TEST(Controllers, PositionBasedTorqueByHand) {
  Fixture f;
  const ImpedanceModel model(f.s.impedance, 1e-3, IntegrationScheme::kExact);
  const PdInverseDynamicsLoop loop(f.s.pb_loop);
  const PositionBasedController pb(f.model, f.axes, model, f.trajectory, loop);
  ControllerInput start = f.in;
  start.q = Vec2(0.35, 1.3);  // the model starts elsewhere than the robot is now
  start.qdot = Vec2(0.2, 0.1);
  const ControllerOutput out = f.cycle(pb, start);

  // the model state is the reset state; its acceleration from Eq. 4
  Vec2 x0, xd0;
  f.x0_at(f.in.t, x0, xd0);
  const Vec2 xm = f.arm.forward_kinematics(start.q), xdm = f.arm.jacobian(start.q) * start.qdot;
  const Mat2 m = f.s.impedance.mass, b = f.s.impedance.damping, k = f.s.impedance.stiffness;
  const Vec2 xddm = m.inverse() * (k * (x0 - xm) + b * (xd0 - xdm) - f.in.F_int_W);
  // Eq. 19 at the desired configuration
  const Vec2 qd = start.q;  // L^-1(x_m) on the same branch
  const Mat2 jd = f.arm.jacobian(qd);
  const Vec2 qdd = jd.inverse() * xdm;
  const Vec2 qddd = jd.inverse() * (xddm - f.arm.jacobian_dot_qdot(qd, qdd));
  // Eq. 5
  const Mat2 p_gain = f.s.pb_loop.p_gain, d_gain = f.s.pb_loop.d_gain;
  const Vec2 tau = f.arm.jacobian(f.in.q).transpose() * f.in.F_int_W + f.arm.bias(f.in.q, f.in.qdot) +
                   f.arm.inertia(f.in.q) * (qddd + d_gain * (qdd - f.in.qdot) + p_gain * (qd - f.in.q));
  EXPECT_LT((out.q_d - qd).norm(), test::kNumericAbsTol);
  EXPECT_LT((out.qdot_d - qdd).norm(), test::kHandLawViaIkRelTol);
  EXPECT_LT((out.tau - tau).norm(), test::kHandLawViaIkRelTol * tau.norm()) << out.tau.transpose() << " vs " << tau.transpose();
  EXPECT_TRUE(out.has_reference);
}

TEST(Controllers, InstantaneousModelTorqueByHand) {
  Fixture f;
  const double dt = 0.01;
  const ImpedanceModel model(f.s.impedance, dt, IntegrationScheme::kEuler);
  const PdInverseDynamicsLoop loop(f.s.im_loop);
  const InstantaneousModelController im(f.model, f.axes, model, f.trajectory, loop);
  const ControllerOutput out = f.cycle(im);

  Vec2 x0, xd0;
  f.x0_at(f.in.t, x0, xd0);
  const Mat2 m = f.s.impedance.mass, b = f.s.impedance.damping, k = f.s.impedance.stiffness;
  auto acc = [&](const Vec2& x, const Vec2& v) { return Vec2(m.inverse() * (k * (x0 - x) + b * (xd0 - v) - f.in.F_int_W)); };
  // Eq. 16 started at the robot, one explicit-Euler step (Eq. 17), Eq. 18 there
  const Vec2 x = f.arm.forward_kinematics(f.in.q), v = f.arm.jacobian(f.in.q) * f.in.qdot;
  const Vec2 x_im = x + dt * v, v_im = v + dt * acc(x, v);
  const Vec2 a_im = acc(x_im, v_im);
  // Eq. 19
  const Vec2 qd = f.arm.inverse_kinematics_near(x_im, f.in.q).q;
  const Mat2 jd = f.arm.jacobian(qd);
  const Vec2 qdd = jd.inverse() * v_im;
  const Vec2 qddd = jd.inverse() * (a_im - f.arm.jacobian_dot_qdot(qd, qdd));
  // Eq. 20
  const Mat2 p_gain = f.s.im_loop.p_gain, d_gain = f.s.im_loop.d_gain;
  const Vec2 tau = f.arm.jacobian(f.in.q).transpose() * f.in.F_int_W + f.arm.bias(f.in.q, f.in.qdot) +
                   f.arm.inertia(f.in.q) * (qddd + d_gain * (qdd - f.in.qdot) + p_gain * (qd - f.in.q));
  EXPECT_LT((out.x_d - x_im).norm(), test::kRoundoffTol);
  EXPECT_LT((out.tau - tau).norm(), test::kHandLawViaIkRelTol * tau.norm()) << out.tau.transpose() << " vs " << tau.transpose();
}

// every method, bare and guarded, on the fixture's arm at 1 kHz, with a second PB-IC object
struct EveryController {
  explicit EveryController(const Fixture& f)
      : model(f.s.impedance, 1e-3, IntegrationScheme::kExact),
        loop(f.s.pb_loop),
        db(f.model, f.axes, model, f.trajectory),
        pb(f.model, f.axes, model, f.trajectory, loop),
        pb_too(f.model, f.axes, model, f.trajectory, loop),
        im(f.model, f.axes, model, f.trajectory, loop),
        limits(limits_of(f.model)),
        guarded_pb(pb, limits),
        guarded_db(db, limits) {}
  static GuardParams limits_of(const RobotModel& m) {
    GuardParams g = GuardParams::for_model(m);
    g.control_period = 1e-3;
    return g;
  }
  std::vector<const ImpedanceController*> all() const { return {&db, &pb, &pb_too, &im, &guarded_pb, &guarded_db}; }
  ImpedanceModel model;
  PdInverseDynamicsLoop loop;
  DynamicsBasedController db;
  PositionBasedController pb, pb_too;
  InstantaneousModelController im;
  GuardParams limits;
  GuardedController guarded_pb, guarded_db;
};

// reset() activates: a cycle on data that was never reset (PB-IC's model state at make_data()'s
// zeros commanded 24 kN m) commands tau = 0, computes no reference and says so, for every
// method bare and guarded; once reset, the same data runs as usual.
TEST(Controllers, AnUpdateBeforeResetCommandsNothingAndSaysSo) {
  Fixture f;
  const EveryController every(f);
  for (const ImpedanceController* c : every.all()) {
    ControllerData data = c->make_data();
    ControllerOutput out = c->make_output();
    out.tau.setConstant(7.0);
    c->update(f.in, data, out);
    EXPECT_TRUE(out.not_reset) << method_key(c->method());
    EXPECT_EQ(out.tau, JointVector::Zero(2)) << method_key(c->method());
    EXPECT_FALSE(out.has_reference);
    c->reset(f.in, data);
    c->update(f.in, data, out);
    EXPECT_FALSE(out.not_reset) << method_key(c->method());
    EXPECT_TRUE(out.tau.allFinite());
    EXPECT_GT(out.tau.norm(), 0.0) << method_key(c->method());
    EXPECT_EQ(out.tau, f.cycle(*c).tau) << method_key(c->method());  // as from a fresh, reset data
  }
}

// each controller's data is its own (controller_data.hpp): data another controller made (of
// another method, or of the same method but another object, or a guard's around it) is neither
// reset nor run, but refused as not reset, tau = 0; a guard reads no fault out of it
TEST(Controllers, DataMadeByAnotherControllerIsRefused) {
  Fixture f;
  const EveryController every(f);
  const std::vector<const ImpedanceController*> all = every.all();
  for (const ImpedanceController* owner : all) {
    for (const ImpedanceController* other : all) {
      if (other == owner) continue;
      ControllerData data = owner->make_data();
      ControllerOutput out = other->make_output();
      other->reset(f.in, data);
      EXPECT_FALSE(data.reset_done) << method_key(owner->method()) << " reset by " << method_key(other->method());
      owner->reset(f.in, data);  // reset by its own controller: still refused by another
      out.tau.setConstant(7.0);
      other->update(f.in, data, out);
      EXPECT_TRUE(out.not_reset) << method_key(owner->method()) << " run by " << method_key(other->method());
      EXPECT_EQ(out.tau, JointVector::Zero(2));
      EXPECT_EQ(other->latched_fault(data), Fault::kNone);
      owner->update(f.in, data, out);  // and its own runs it
      EXPECT_FALSE(out.not_reset);
      EXPECT_EQ(out.tau, f.cycle(*owner).tau) << method_key(owner->method());
    }
  }
}

TEST(Controllers, WithoutFeedforwardTheInnerLoopDropsQddotD) {
  Fixture f;
  const ImpedanceModel model(f.s.impedance, 0.01, IntegrationScheme::kEuler);
  InnerLoopParams params = f.s.im_loop;
  const PdInverseDynamicsLoop with_ff(params);
  params.acceleration_feedforward = false;
  const PdInverseDynamicsLoop without_ff(params);
  const InstantaneousModelController with(f.model, f.axes, model, f.trajectory, with_ff);
  const InstantaneousModelController without(f.model, f.axes, model, f.trajectory, without_ff);
  const ControllerOutput a = f.cycle(with), b = f.cycle(without);
  const Vec2 qddot_d = a.qddot_d;
  EXPECT_LT((Vec2(a.tau - b.tau) - f.arm.inertia(f.in.q) * qddot_d).norm(), test::kHandLawRelTol * a.tau.norm());
}

// a user's own inner loop plugs in: here one that commands a constant torque, and keeps the
// joint reference it was given
class ConstantTorqueLoop final : public InnerLoop {
 public:
  JointVector torque(const RobotData&, const TaskJacobian&, const ControllerInput&, const JointVector& q_d,
                     const JointVector& qdot_d, const JointVector& qddot_d) const noexcept override {
    seen_q_d = q_d;
    seen_qdot_d = qdot_d;
    seen_qddot_d = qddot_d;
    return Vec2(1.5, -2.5);
  }
  mutable JointVector seen_q_d, seen_qdot_d, seen_qddot_d;  // a test's record, not a loop's state
};

TEST(Controllers, TheInnerLoopIsReplaceable) {
  Fixture f;
  const ImpedanceModel model(f.s.impedance, 1e-3, IntegrationScheme::kExact);
  const ConstantTorqueLoop loop;
  const PositionBasedController pb(f.model, f.axes, model, f.trajectory, loop);
  const ControllerOutput out = f.cycle(pb);
  EXPECT_EQ(Vec2(out.tau), Vec2(1.5, -2.5));
  EXPECT_TRUE(out.has_reference);  // the reference is still computed for the loop
  EXPECT_TRUE(out.q_d.allFinite());
  // the loop was given the reference the controller outputs
  EXPECT_EQ(loop.seen_q_d, out.q_d);
  EXPECT_EQ(loop.seen_qdot_d, out.qdot_d);
  EXPECT_EQ(loop.seen_qddot_d, out.qddot_d);
}

TEST(ImpedanceModel, StepSchemesAgreeWithTheExponential) {
  const RobotScenario s = RobotScenario::paper_nominal();
  const TaskVector x0 = Vec2(0.5, 0.1), xd0 = Vec2(0.0, 0.2), f = Vec2(30.0, 0.0);
  TaskVector xe = Vec2(0.45, 0.0), ve = Vec2(0.1, 0.0);
  TaskVector xr = xe, vr = ve;
  ImpedanceModel(s.impedance, 1e-3, IntegrationScheme::kExact).step(xe, ve, x0, xd0, f);
  ImpedanceModel(s.impedance, 1e-3, IntegrationScheme::kRk4).step(xr, vr, x0, xd0, f);
  EXPECT_LT((xe - xr).norm(), test::kRoundoffTol);
  EXPECT_LT((ve - vr).norm(), test::kNumericAbsTol);
  // and the exact step is the exponential of the continuous model
  Eigen::Matrix<double, 5, 5> z = Eigen::Matrix<double, 5, 5>::Zero();
  const Mat2 mi = Mat2(s.impedance.mass).inverse(), k = s.impedance.stiffness, b = s.impedance.damping;
  z.block<2, 2>(0, 2).setIdentity();
  z.block<2, 2>(2, 0) = -mi * k;
  z.block<2, 2>(2, 2) = -mi * b;
  z.block<2, 1>(2, 4) = mi * (k * Vec2(x0) + b * Vec2(xd0) - Vec2(f));
  Eigen::Matrix<double, 5, 1> start;
  start << 0.45, 0.0, 0.1, 0.0, 1.0;
  const Eigen::Matrix<double, 5, 1> end = (z * 1e-3).exp() * start;
  EXPECT_LT((end.head<2>() - Vec2(xe)).norm(), 1e-14);
}

TEST(ImpedanceModel, EverySizeFromOneToSixStepsAsTheDecoupledAxes) {
  // a diagonal impedance is m independent 1-D models: the map of each size (one run-time-sized
  // discretisation, numeric/discretize.cpp) must give the 1-D model's step on each axis
  const RobotScenario s = RobotScenario::paper_nominal();
  const double mass = s.impedance.mass(0, 0), damping = s.impedance.damping(0, 0), stiffness = s.impedance.stiffness(0, 0);
  ImpedanceParams one;
  one.mass = TaskMatrix::Constant(1, 1, mass);
  one.damping = TaskMatrix::Constant(1, 1, damping);
  one.stiffness = TaskMatrix::Constant(1, 1, stiffness);
  const ImpedanceModel single(one, 1e-3, IntegrationScheme::kExact);
  for (int m = 1; m <= 6; ++m) {
    ImpedanceParams p;
    p.mass = mass * TaskMatrix::Identity(m, m);
    p.damping = damping * TaskMatrix::Identity(m, m);
    p.stiffness = stiffness * TaskMatrix::Identity(m, m);
    ASSERT_TRUE(p.validate("impedance.", m).empty()) << m;
    const ImpedanceModel model(p, 1e-3, IntegrationScheme::kExact);
    TaskVector x(m), v(m), x0(m), v0(m), f(m);
    for (int i = 0; i < m; ++i) {
      x(i) = 0.4 + 0.01 * i;
      v(i) = 0.1 * (i - 2);
      x0(i) = 0.5;
      v0(i) = 0.05 * i;
      f(i) = 10.0 * i;
    }
    TaskVector xm = x, vm = v;
    model.step(xm, vm, x0, v0, f);
    for (int i = 0; i < m; ++i) {
      TaskVector xi = TaskVector::Constant(1, x(i)), vi = TaskVector::Constant(1, v(i));
      single.step(xi, vi, TaskVector::Constant(1, x0(i)), TaskVector::Constant(1, v0(i)), TaskVector::Constant(1, f(i)));
      EXPECT_NEAR(xm(i), xi(0), test::kRoundoffTol) << "size " << m << " axis " << i;
      EXPECT_NEAR(vm(i), vi(0), test::kRoundoffTol) << "size " << m << " axis " << i;
    }
  }
}

TEST(ImpedanceModel, ValidationRejectsNonSpdMatrices) {
  ImpedanceParams p = ImpedanceParams::identity(2);
  p.mass << 1, 2, 2, 1;            // symmetric, indefinite
  p.damping << 1, 0.5, 0, 1;       // not symmetric
  p.stiffness << 1, 0, 0, std::nan("");
  const ParamErrors e = p.validate("impedance.", 2);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].message().find("impedance.mass"), std::string::npos);
  EXPECT_NE(e[0].message().find("positive definite"), std::string::npos);
  EXPECT_NE(e[1].message().find("symmetric"), std::string::npos);
  EXPECT_NE(e[2].message().find("finite"), std::string::npos);
  // and a matrix of the wrong size, named with its shape
  const ParamErrors wrong = ImpedanceParams::identity(3).validate("impedance.", 2);
  ASSERT_EQ(wrong.size(), 3u);
  EXPECT_NE(wrong[0].message().find("impedance.mass"), std::string::npos);
  EXPECT_NE(wrong[0].message().find("3 x 3"), std::string::npos);
  EXPECT_NE(wrong[0].message().find("must be 2 x 2"), std::string::npos);
}

TEST(Wall, PushesOnlyWhenPenetratedAlongItsNormal) {
  using Vec3 = Eigen::Vector3d;
  WallParams p;
  p.point = Vec3(0.5, 0.0, 0.0);
  p.normal = Vec3(1.0, 0.0, 0.0);
  p.stiffness = 1e5;
  p.damping = 100.0;
  const Wall wall(p);
  EXPECT_EQ(wall.force(Vec3(0.49, 0.3, 0.0), Vec3(1.0, 0.0, 0.0)), Vec3::Zero());
  const Vec3 f = wall.force(Vec3(0.501, 0.3, 0.2), Vec3(0.0, 2.0, -1.0));  // sliding: no normal speed
  EXPECT_NEAR(f.x(), 100.0, test::kNumericAbsTol);  // F_int on the wall, along +n
  EXPECT_DOUBLE_EQ(f.y(), 0.0);
  EXPECT_DOUBLE_EQ(f.z(), 0.0);
  EXPECT_EQ(wall.force(Vec3(0.501, 0.0, 0.0), Vec3(-5.0, 0.0, 0.0)), Vec3::Zero());  // leaving fast: never pulls
  // a tilted plane in 3-D: the force is along its normal, K_e times the depth below it
  WallParams tilted = p;
  tilted.normal = Vec3(1.0, 0.0, 1.0).normalized();
  tilted.damping = 0.0;
  const Vec3 inside = p.point + 0.002 * tilted.normal + Vec3(0.0, 0.7, 0.0);
  const Vec3 g = Wall(tilted).force(inside, Vec3::Zero());
  EXPECT_LT((g - 1e5 * 0.002 * tilted.normal).norm(), test::kNumericAbsTol);
}

// closed-loop runs of the paper's nominal task, shortened
RobotScenario short_nominal(double control_period) {
  RobotScenario s = RobotScenario::paper_nominal();
  s.simulation.duration = 1.2;
  s.simulation.control_period = control_period;
  return s;
}

TEST(ClosedLoop, PerfectModelFollowsTheIdealImpedance) {
  const RobotScenario s = short_nominal(1e-4);  // control period = plant step
  const RunMetrics db = run_robot_scenario(s, Method::kDynamicsBased).metrics;
  const RunMetrics im = run_robot_scenario(s, Method::kInstantaneousModel).metrics;
  const RunMetrics pb = run_robot_scenario(s, Method::kPositionBased).metrics;
  // within 0.1 mm over a task whose contact force peaks near 500 N
  EXPECT_LT(db.peak_impedance_error, 1e-4);
  EXPECT_LT(im.peak_impedance_error, 1e-4);
  // PB-IC's robot leaves its model when contact pushes it off, and the inner loop, not the
  // impedance, brings it back: its error is larger (measured: 2.8 times DB-IC's RMS, 4.8e-5 m)
  EXPECT_GT(pb.rms_impedance_error, db.rms_impedance_error);
  EXPECT_GT(pb.peak_impedance_error, db.peak_impedance_error);
  EXPECT_FALSE(db.diverged || im.diverged || pb.diverged);
}

TEST(ClosedLoop, SteadyForceIsTheSpringsInSeries) {
  // F = K_m K_e / (K_m + K_e) * (x_inside - x_wall) along the normal
  const RobotScenario s = short_nominal(1e-3);
  const double km = 62500.0, ke = s.wall.stiffness;
  const double expected = km * ke / (km + ke) * (s.task.depth);
  for (Method m : kAllMethods) {
    const RunMetrics r = run_robot_scenario(s, m).metrics;
    EXPECT_NEAR(r.ideal_steady_force, expected, test::kSteadyForceRelTol * expected) << method_name(m);
    EXPECT_NEAR(r.steady_force, expected, test::kRobotSteadyForceRelTol * expected) << method_name(m);
  }
}

TEST(ClosedLoop, TheWallPushesTheModelBack) {
  // the ideal impedance settles between the wall and x_0: inside the wall, short of x_0
  const RobotScenario s = short_nominal(1e-3);
  const auto r = run_robot_scenario(s, Method::kDynamicsBased);
  const auto& inside = r.samples[static_cast<std::size_t>(0.9 / 1e-3)];  // late in the first inside phase
  ASSERT_TRUE(inside.x0_inside());
  EXPECT_GT(inside.x_ideal.x(), s.wall.point.x());
  EXPECT_LT(inside.x_ideal.x(), s.wall.point.x() + s.task.depth);
  EXPECT_GT(inside.force.x(), 0.0);
  EXPECT_EQ(r.metrics.ideal_contact_losses, 0);
}

}  // namespace
}  // namespace impctl
