// The simulation and the controllers on a robot that is not the paper's arm: the 7-joint Panda
// (models/panda.xml through MuJoCo, models/panda.urdf through KDL), its end effector pressed into
// a tilted plane of W by each method. Checked against the closed form of two springs in series,
// and the two libraries against each other.
#include <gtest/gtest.h>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/sim/simulation.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

struct PandaPress {
  double k_m = 4000.0;   // the impedance's stiffness [N/m], isotropic
  double k_e = 1e4;      // the plane's [N/m]
  double gap = 0.01;     // from the start position to the plane, along its normal [m]
  double depth = 0.01;   // x_0 beyond the plane [m]
  Eigen::Vector3d normal = Eigen::Vector3d(1.0, 0.5, -0.5).normalized();  // into the plane, in W

  /// F along n at rest: the springs in series, K_m K_e / (K_m + K_e) times x_0's depth [N]
  double steady_force() const { return k_m * k_e / (k_m + k_e) * depth; }

  SimulationResult run(const RobotModel& panda, Method method) const {
    const TaskAxes axes = TaskAxes::translation();
    JointVector home(7);
    home << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // franka_ros's ready pose [rad]
    RobotData d = panda.make_data();
    panda.compute_kinematics(home, d);
    const Eigen::Vector3d p0 = d.X_WE.translation();
    WallParams w;
    w.point = p0 + gap * normal;
    w.normal = normal;
    w.stiffness = k_e;
    const Wall wall(w);
    const ConstantTrajectory x0(TaskVector(p0 + (gap + depth) * normal));
    ImpedanceParams z;
    z.mass = 10.0 * TaskMatrix::Identity(3, 3);
    z.damping = 400.0 * TaskMatrix::Identity(3, 3);
    z.stiffness = k_m * TaskMatrix::Identity(3, 3);
    SimulationSettings s;
    s.duration = 1.5;
    s.plant_step = 1e-4;
    s.control_period = 1e-3;
    const ImpedanceModel model(z, s.control_period, IntegrationScheme::kExact);
    InnerLoopParams gains;  // a stiff inner loop: PB-IC's robot follows its model closely
    gains.p_gain = 2500.0 * JointMatrix::Identity(7, 7);
    gains.d_gain = 100.0 * JointMatrix::Identity(7, 7);
    const PdInverseDynamicsLoop loop(gains);
    const Simulation sim(panda, axes, wall, z, x0, ForceSensorParams{}, s);
    switch (method) {
      case Method::kDynamicsBased: return sim.run(DynamicsBasedController(panda, axes, model, x0), home);
      case Method::kPositionBased: return sim.run(PositionBasedController(panda, axes, model, x0, loop), home);
      case Method::kInstantaneousModel: break;
    }
    return sim.run(InstantaneousModelController(panda, axes, model, x0, loop), home);
  }
};

std::shared_ptr<const RobotModel> mujoco_panda() {
  mujoco::MujocoLoadOptions o;
  o.site = "panda_link8";
  return mujoco::load_mjcf(std::string(IMPCTL_SOURCE_DIR) + "/models/panda.xml", o).model;
}

std::shared_ptr<const RobotModel> kdl_panda() {
  kdl::KdlLoadOptions o;
  o.tip_link = "panda_link8";
  return kdl::load_urdf(std::string(IMPCTL_SOURCE_DIR) + "/models/panda.urdf", o).model;
}

TEST(SimulationAnyRobot, ThePandaPressesATiltedPlaneWithTheSpringsInSeries) {
  const PandaPress press;
  const auto panda = mujoco_panda();
  ASSERT_TRUE(panda);
  for (Method m : kAllMethods) {
    const SimulationResult r = press.run(*panda, m);
    ASSERT_FALSE(r.metrics.diverged) << method_name(m) << ": " << r.metrics.status;
    const SimulationSample& last = r.samples.back();
    ASSERT_TRUE(last.in_contact) << method_name(m);
    // F_int along the plane's normal only (frictionless), of the springs' magnitude
    const Eigen::Vector3d f = last.force;
    EXPECT_NEAR(f.dot(press.normal), press.steady_force(), test::kRobotSteadyForceRelTol * press.steady_force())
        << method_name(m);
    EXPECT_LT((f - f.dot(press.normal) * press.normal).norm(), 1e-9 * f.norm()) << method_name(m);
    // the ideal impedance, in the same plane, settles to the same force
    EXPECT_NEAR(Eigen::Vector3d(last.force_ideal).dot(press.normal), press.steady_force(),
                test::kRobotSteadyForceRelTol * press.steady_force())
        << method_name(m);
    // at rest
    EXPECT_LT(last.xdot.norm(), 1e-3) << method_name(m);
  }
}

TEST(SimulationAnyRobot, KdlAndMujocoGiveTheSameRun) {
  const PandaPress press;
  const auto a = mujoco_panda(), b = kdl_panda();
  ASSERT_TRUE(a && b);
  const SimulationResult ra = press.run(*a, Method::kDynamicsBased), rb = press.run(*b, Method::kDynamicsBased);
  ASSERT_EQ(ra.samples.size(), rb.samples.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < ra.samples.size(); ++k) {
    worst = std::max(worst, (ra.samples[k].x - rb.samples[k].x).norm());
  }
  // the two libraries' terms agree to kMujocoInertiaRelTol (MuJoCo rebuilds the inertia tensors)
  EXPECT_LT(worst, 1e-7) << "largest end-effector difference " << worst << " m";
  RecordProperty("kdl_vs_mujoco_max_position_difference_m", std::to_string(worst));
}

TEST(SimulationAnyRobot, TheGuardTakesItsJointLimitsFromTheModel) {
  // the Panda's URDF: position limits and efforts (franka_ros's joint_limits.yaml)
  const auto panda = kdl_panda();
  ASSERT_TRUE(panda);
  const GuardParams g = GuardParams::for_model(*panda);
  ASSERT_TRUE(g.validate("guard.", 7).empty());
  EXPECT_DOUBLE_EQ(g.joint_min(0), -2.8973);
  EXPECT_DOUBLE_EQ(g.joint_max(3), -0.0698);
  EXPECT_DOUBLE_EQ(g.max_torque(0), 87.0);
  EXPECT_DOUBLE_EQ(g.max_torque(6), 12.0);
  // and both libraries read the same limits from their files
  const auto mujoco = mujoco_panda();
  ASSERT_TRUE(mujoco);
  const GuardParams h = GuardParams::for_model(*mujoco);
  EXPECT_EQ(g.joint_min, h.joint_min);
  EXPECT_EQ(g.joint_max, h.joint_max);
  EXPECT_EQ(g.max_torque, h.max_torque);
  // a model without limits (the paper's arm) keeps the defaults: unlimited range, 87 N m
  const GuardParams p = GuardParams::for_model(*kdl::load_urdf(std::string(IMPCTL_SOURCE_DIR) + "/models/two_link.urdf",
                                                              kdl::KdlLoadOptions{"", "tip", std::nullopt, {}})
                                                     .model);
  EXPECT_EQ(p.max_torque, GuardParams(2).max_torque);
}

}  // namespace
}  // namespace impctl
