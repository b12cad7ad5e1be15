// The posture impedance in the null space of a redundant arm (null_space.hpp): the
// dynamically consistent projector leaves the end effector's acceleration alone, whatever the
// posture torque; the kinematic one does not; and on the Panda in closed loop the posture
// impedance holds the elbow where the task alone lets it drift.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>
#include <random>

#include "impctl/control/db_ic.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/sim/simulation.hpp"
#include "test_support.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

std::shared_ptr<const RobotModel> panda() {
  mujoco::MujocoLoadOptions o;
  o.site = "panda_link8";
  return mujoco::load_mjcf(std::string(IMPCTL_SOURCE_DIR) + "/models/panda.xml", o).model;
}

JointVector home() {
  JointVector q(7);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // franka_ros's ready pose [rad]
  return q;
}

// xddot = J H^-1 (tau - h) + Jdot qdot: the end effector's acceleration under tau, no contact
TaskVector task_acceleration(const RobotData& d, const TaskAxes& axes, const JointVector& tau) {
  const JointVector qddot = d.H.ldlt().solve(tau - d.h);
  return axes.select_rows(d.J_WE) * qddot + axes.select(d.Jdot_qdot_WE);
}

TEST(NullSpace, TheDynamicallyConsistentProjectorDoesNotDisturbTheTask) {
  const auto robot = panda();
  ASSERT_TRUE(robot);
  const TaskAxes axes = TaskAxes::translation();
  const JacobianDamping rule;
  RobotData d = robot->make_data();
  std::mt19937_64 rng(test::kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0, kinematic_least = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200; ++trial) {
    JointVector q = home(), qdot(7), tau(7), posture_a(7), posture_b(7);
    for (int i = 0; i < 7; ++i) {
      q(i) += 0.4 * u(rng);
      qdot(i) = u(rng);
      tau(i) = 20.0 * u(rng);
      posture_a(i) = 30.0 * u(rng);
      posture_b(i) = 30.0 * u(rng);
    }
    robot->compute(q, qdot, d);
    const TaskJacobian j = axes.select_rows(d.J_WE);
    const DampedInverse inv(j, rule);
    ASSERT_EQ(inv.conditioning().status, JacobianStatus::kRegular) << trial;  // the exact projector
    const auto with = [&](NullSpaceProjector kind, const JointVector& posture) {
      return task_acceleration(d, axes, tau + null_space_projection(kind, d, j, posture, 0.0, rule));
    };
    const TaskVector a0 = task_acceleration(d, axes, tau);
    const TaskVector a = with(NullSpaceProjector::kDynamicallyConsistent, posture_a);
    const TaskVector b = with(NullSpaceProjector::kDynamicallyConsistent, posture_b);
    // the posture torques differ by tens of N m; the end effector's acceleration by rounding only
    worst = std::max({worst, (a - a0).norm(), (b - a0).norm()});
    // the kinematic projector removes J^T's component only: it does accelerate the end effector
    kinematic_least = std::min(kinematic_least, (with(NullSpaceProjector::kKinematic, posture_a) - a0).norm());
    // and both leave a torque that J^T cannot make (they are projectors: N^T N^T = N^T)
    const JointVector once = null_space_projection(NullSpaceProjector::kDynamicallyConsistent, d, j, posture_a, 0.0, rule);
    const JointVector twice = null_space_projection(NullSpaceProjector::kDynamicallyConsistent, d, j, once, 0.0, rule);
    EXPECT_LT((twice - once).norm(), 1e-9 * (1.0 + once.norm())) << trial;
  }
  EXPECT_LT(worst, 1e-9) << "task-space acceleration change [m/s^2]";
  EXPECT_GT(kinematic_least, 1e-6) << "the kinematic projector should disturb the task";
  RecordProperty("max_task_acceleration_change", std::to_string(worst));
}

TEST(NullSpace, TheRegularisationIsContinuousAndBoundedAtASingularity) {
  // the planar arm on the task {x} is redundant (two joints, one coordinate), and singular when
  // stretched along x (q = 0: J_x = 0)
  const PlanarTwoLinkModel arm(PlanarTwoLinkParams{});
  const TaskAxes x = TaskAxes::parse("x").value();
  const JacobianDamping rule;
  RobotData d = arm.make_data();
  const JointVector tau = Eigen::Vector2d(10.0, -4.0);
  const auto projected = [&](double q2, JacobianConditioning* c = nullptr) {
    arm.compute(Eigen::Vector2d(0.0, q2), JointVector::Zero(2), d);
    const TaskJacobian j = x.select_rows(d.J_WE);
    const DampedInverse inv(j, rule);
    if (c) *c = inv.conditioning();
    return null_space_projection(NullSpaceProjector::kDynamicallyConsistent, d, j, tau, inv.conditioning().damping, rule);
  };
  JacobianConditioning at_singularity;
  const JointVector p = projected(0.0, &at_singularity);
  ASSERT_EQ(at_singularity.status, JacobianStatus::kNearSingular);
  EXPECT_TRUE(p.allFinite());
  EXPECT_LE(p.norm(), 2.0 * tau.norm());  // J = 0: nothing to remove, the regularised N^T is I
  // continuous across the edge of the singular region (sigma_min = epsilon), where the
  // regularisation starts from zero: find it by bisection on q2
  double lo = 1e-6, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    JacobianConditioning c;
    projected(mid, &c);
    (c.status == JacobianStatus::kNearSingular ? lo : hi) = mid;
  }
  EXPECT_LT((projected(lo) - projected(hi)).norm(), 1e-6 * tau.norm());
  // and deep inside the region it is bounded as the pose approaches the singularity
  for (double q2 : {1e-2, 1e-4, 1e-8}) EXPECT_LE(projected(q2).norm(), 2.0 * tau.norm()) << q2;
}

TEST(NullSpace, ParamsAreValidatedByName) {
  NullSpaceParams p;
  p.enabled = true;
  p.posture = JointVector::Zero(7);
  p.stiffness = JointVector::Constant(6, 10.0);
  p.damping = JointVector::Constant(7, -1.0);
  const ParamErrors e = p.validate("null_space.", 7);
  ASSERT_GE(e.size(), 2u);
  EXPECT_EQ(e[0].field, "null_space.stiffness");
  EXPECT_NE(e[0].message().find("must have 7"), std::string::npos);
  EXPECT_EQ(e[1].field, "null_space.damping[1]");
  EXPECT_TRUE(NullSpaceParams{}.validate("null_space.", 7).empty());  // off: nothing to check
}

// DB-IC holds the end effector at a point on the Panda for 3 s, in free space, from rest 0.3 rad
// off the posture along the null space (the elbow elsewhere, the end effector at the point).
// Without a posture impedance the elbow stays where it is; with it, the elbow returns to q_ns
// while the end effector stays where the task holds it.
TEST(NullSpace, OnThePandaThePostureHoldsTheElbowAndLeavesTheTask) {
  const auto robot = panda();
  ASSERT_TRUE(robot);
  const TaskAxes axes = TaskAxes::translation();
  RobotData d = robot->make_data();
  robot->compute_kinematics(home(), d);
  const TaskVector x_home = axes.select_position(d.X_WE.translation());
  const ConstantTrajectory hold(x_home);
  ImpedanceParams z;
  z.mass = 10.0 * TaskMatrix::Identity(3, 3);
  z.damping = 400.0 * TaskMatrix::Identity(3, 3);
  z.stiffness = 4000.0 * TaskMatrix::Identity(3, 3);
  const ImpedanceModel model(z, 1e-3, IntegrationScheme::kExact);
  NullSpaceParams posture;
  posture.enabled = true;
  posture.posture = home();
  posture.stiffness = JointVector::Constant(7, 20.0);
  posture.damping = JointVector::Constant(7, 5.0);
  const DynamicsBasedController with(*robot, axes, model, hold, {}, posture);
  const DynamicsBasedController without(*robot, axes, model, hold);
  NullSpaceParams kinematic_posture = posture;
  kinematic_posture.projector = NullSpaceProjector::kKinematic;
  const DynamicsBasedController kinematic(*robot, axes, model, hold, {}, kinematic_posture);
  WallParams far;
  far.point = Eigen::Vector3d(10.0, 0.0, 0.0);  // never reached
  const Wall wall(far);
  SimulationSettings s;
  s.duration = 3.0;
  // start 0.3 rad off the posture along the null space (the joint motion J does not see)
  const TaskJacobian j = axes.select_rows(d.J_WE);
  const Eigen::MatrixXd jd = j;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(jd);
  Eigen::VectorXd ns = lu.kernel().col(0);
  ns *= 0.3 / ns.norm();
  JointVector start = home() + JointVector(ns);
  // the task's point stays x_home to first order; move the start onto it exactly
  for (int k = 0; k < 20; ++k) {
    robot->compute_kinematics(start, d);
    const TaskJacobian jk = axes.select_rows(d.J_WE);
    const TaskVector e = x_home - axes.select_position(d.X_WE.translation());
    start += jk.transpose() * TaskMatrix(jk * jk.transpose()).ldlt().solve(e);
  }
  const Simulation sim(*robot, axes, wall, z, hold, ForceSensorParams{}, s);
  const SimulationResult a = sim.run(with, start), b = sim.run(without, start), c = sim.run(kinematic, start);
  ASSERT_FALSE(a.metrics.diverged || b.metrics.diverged || c.metrics.diverged);
  const auto excursion = [&](const SimulationResult& r) {
    double worst = 0.0;
    for (const auto& x : r.samples) worst = std::max(worst, (x.x - x_home).norm());
    return worst;
  };
  const double posture_error_with = (a.samples.back().q - home()).norm();
  const double posture_error_without = (b.samples.back().q - home()).norm();
  // the posture impedance brings the elbow back (either projector); the task alone does not
  EXPECT_LT(posture_error_with, 0.1 * (start - home()).norm()) << posture_error_with;
  EXPECT_LT((c.samples.back().q - home()).norm(), 0.1 * (start - home()).norm());
  EXPECT_GT(posture_error_without, 0.5 * (start - home()).norm()) << posture_error_without;
  // and the end effector stays at the point: with the dynamically consistent projector to a
  // few micrometres (measured 3.7e-6 m), a fiftieth of what the kinematic one lets through
  // (measured 7.4e-4 m) ...
  const double worst = excursion(a), kinematic_worst = excursion(c);
  EXPECT_LT(worst, 1e-5) << "end-effector excursion with the posture impedance [m]";
  EXPECT_LT(worst, 0.02 * kinematic_worst) << worst << " vs kinematic " << kinematic_worst;
  // ... and what remains is the zero-order hold's (the torque held over a control period while
  // the arm moves): ten times the control rate, at least five times less
  SimulationSettings fast = s;
  fast.control_period = fast.plant_step;
  const ImpedanceModel fast_model(z, fast.control_period, IntegrationScheme::kExact);
  const DynamicsBasedController fast_with(*robot, axes, fast_model, hold, {}, posture);
  const double fast_worst = excursion(Simulation(*robot, axes, wall, z, hold, ForceSensorParams{}, fast).run(fast_with, start));
  EXPECT_LT(fast_worst, 0.2 * worst) << fast_worst << " at 10 kHz vs " << worst << " at 1 kHz";
  std::printf("excursion: dynamically consistent %.3g m (10 kHz: %.3g m), kinematic %.3g m\n", worst, fast_worst,
              kinematic_worst);
  RecordProperty("posture_error_with_rad", std::to_string(posture_error_with));
  RecordProperty("posture_error_without_rad", std::to_string(posture_error_without));
  RecordProperty("task_excursion_m", std::to_string(worst));
}

}  // namespace
}  // namespace impctl
