// Wrenches: a tool on the end effector (payload.hpp) against KDL with the tool as a URDF link,
// and the wrist force/torque sensor's conventions, tool gravity compensation and taring
// (force_torque_sensor.hpp) against hand calculations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "impctl/control/force_torque_sensor.hpp"
#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/so3.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

std::string panda_urdf() {
  std::ifstream in(std::string(IMPCTL_SOURCE_DIR) + "/models/panda.urdf");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// the Panda's URDF with a tool link on panda_link8 (a fixed joint, no offset: E stays E)
std::string panda_with_tool_urdf(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
  std::string urdf = panda_urdf();
  std::ostringstream tool;
  tool.precision(17);
  tool << "<link name='tool'><inertial><origin xyz='" << com.x() << " " << com.y() << " " << com.z()
       << "' rpy='0 0 0'/><mass value='" << mass << "'/><inertia ixx='" << inertia(0, 0) << "' ixy='" << inertia(0, 1)
       << "' ixz='" << inertia(0, 2) << "' iyy='" << inertia(1, 1) << "' iyz='" << inertia(1, 2) << "' izz='"
       << inertia(2, 2) << "'/></inertial></link>"
       << "<joint name='tool_mount' type='fixed'><parent link='panda_link8'/><child link='tool'/>"
       << "<origin xyz='0 0 0' rpy='0 0 0'/></joint></robot>";
  urdf.replace(urdf.rfind("</robot>"), 8, tool.str());
  return urdf;
}

TEST(Payload, TheToolsDynamicsAreKdlsWithTheToolAsALink) {
  PayloadParams tool;
  tool.mass = 1.3;
  tool.com_E = Eigen::Vector3d(0.02, -0.01, 0.09);
  tool.inertia_E << 0.004, 0.0002, -0.0001, 0.0002, 0.005, 0.0003, -0.0001, 0.0003, 0.003;
  kdl::KdlLoadOptions bare, tooled;
  bare.tip_link = "panda_link8";
  tooled.tip_link = "tool";
  auto base = kdl::load_urdf_string(panda_urdf(), bare);
  auto with_link = kdl::load_urdf_string(panda_with_tool_urdf(tool.mass, tool.com_E, tool.inertia_E), tooled);
  ASSERT_TRUE(base.ok() && with_link.ok());
  const RobotWithPayload mine(std::shared_ptr<const RobotModel>(std::move(base.model)), tool);
  RobotData a = mine.make_data(), b = with_link.model->make_data();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), speed(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q(7), qdot(7);
    for (int i = 0; i < 7; ++i) {
      q(i) = angle(rng);
      qdot(i) = speed(rng);
    }
    mine.compute(q, qdot, a);
    with_link.model->compute(q, qdot, b);
    EXPECT_NEAR((a.H - b.H).norm(), 0.0, 1e-9 * b.H.norm()) << trial;
    EXPECT_NEAR((a.h - b.h).norm(), 0.0, 1e-9 * b.h.norm()) << trial;
    EXPECT_NEAR((a.J_WE - b.J_WE).norm(), 0.0, 1e-12);
  }
  // and the bare arm differs from the tooled one by the tool's weight: the test can fail
  RobotData c = mine.base().make_data();
  JointVector q = JointVector::Zero(7), qdot = JointVector::Zero(7);
  mine.base().compute(q, qdot, c);
  mine.compute(q, qdot, a);
  EXPECT_GT((a.h - c.h).norm(), 0.5);
}

// The hand calculation of the header's conventions: E at the identity; the sensor 5 cm above
// E's origin (along z), turned 90 degrees about z; the end effector pushes the environment with
// 10 N along +x at E. The environment pushes the tool with -10 N x at E, whose moment about S is
// (p_E - p_S) x f = (0, 0, -0.05) x (-10, 0, 0) = (0, 0.5, 0) N m; in S (R_SW (x, y, z) =
// (y, -x, z)) f_S = (0, 10, 0) N and n_S = (0.5, 0, 0) N m.
ForceTorqueSensorParams turned_mount() {
  ForceTorqueSensorParams p;
  p.X_ES = Eigen::Isometry3d::Identity();
  p.X_ES.linear() = so3_exp(Eigen::Vector3d(0.0, 0.0, M_PI / 2.0));
  p.X_ES.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
  return p;
}

TEST(ForceTorqueSensor, ThePushOfTheHandCalculation) {
  const ForceTorqueSensorParams mount = turned_mount();
  SpatialVector F_int_W;
  F_int_W << 10.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  const Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  const SpatialVector reading = ForceTorqueSensor::reading_S(mount, 0.0, Eigen::Vector3d::Zero(), F_int_W, X_WE,
                                                             kGravity, SpatialVector::Zero());
  SpatialVector want;
  want << 0.0, 10.0, 0.0, 0.5, 0.0, 0.0;
  EXPECT_NEAR((reading - want).norm(), 0.0, 1e-12) << reading.transpose();
  const ForceTorqueSensor sensor(mount);
  EXPECT_NEAR((sensor.contact_wrench_W(want, X_WE, kGravity) - F_int_W).norm(), 0.0, 1e-12);
  // the opposite sign convention reads the opposite wrench, and gives the same F_int
  ForceTorqueSensorParams minus = mount;
  minus.sign = -1;
  EXPECT_NEAR((ForceTorqueSensor(minus).contact_wrench_W(-want, X_WE, kGravity) - F_int_W).norm(), 0.0, 1e-12);
}

TEST(ForceTorqueSensor, TheToolsWeightOfTheHandCalculation) {
  // 1 kg at 10 cm along S's z, E level: the sensor reads its weight (0, 0, -9.81) N in S and no
  // moment; E turned 90 degrees about W's x (S's z now along -y of W): the weight is along S's
  // +y... (R_SW g) and its moment c x f about S
  ForceTorqueSensorParams p = turned_mount();
  p.tool_mass = 1.0;
  p.tool_com_S = Eigen::Vector3d(0.0, 0.0, 0.1);
  const ForceTorqueSensor sensor(p);
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  SpatialVector want;
  want << 0.0, 0.0, -9.81, 0.0, 0.0, 0.0;
  EXPECT_NEAR((sensor.tool_gravity_S(X_WE, kGravity) - want).norm(), 0.0, 1e-12);
  X_WE.linear() = so3_exp(Eigen::Vector3d(M_PI / 2.0, 0.0, 0.0));
  // R_WS = R_x(90) R_z(90): S's axes in W are x_S = (0, 1, 0)... g in S = R_SW (0, 0, -9.81)
  const Eigen::Matrix3d R_WS = X_WE.linear() * p.X_ES.linear();
  const Eigen::Vector3d g_S = R_WS.transpose() * kGravity;
  EXPECT_NEAR((g_S - Eigen::Vector3d(-9.81, 0.0, 0.0)).norm(), 0.0, 1e-12);  // by hand: x_S points up
  want << -9.81, 0.0, 0.0, 0.0, -0.981, 0.0;  // (0, 0, 0.1) x (-9.81, 0, 0) = (0, -0.981, 0)
  EXPECT_NEAR((sensor.tool_gravity_S(X_WE, kGravity) - want).norm(), 0.0, 1e-12);
}

TEST(ForceTorqueSensor, TheToolsWeightIsCompensatedAtEveryPoseAndAContactRecovered) {
  std::mt19937 rng(13);
  std::normal_distribution<double> n(0.0, 1.0);
  ForceTorqueSensorParams p = turned_mount();
  p.tool_mass = 0.8;
  p.tool_com_S = Eigen::Vector3d(0.01, 0.02, 0.07);
  const ForceTorqueSensor sensor(p);
  for (int i = 0; i < 100; ++i) {
    Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
    X_WE.linear() = so3_exp(3.0 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized() * std::abs(n(rng)));
    X_WE.translation() = Eigen::Vector3d(n(rng), n(rng), n(rng));
    SpatialVector F_int_W;
    F_int_W << 20.0 * n(rng), 20.0 * n(rng), 20.0 * n(rng), n(rng), n(rng), n(rng);
    const SpatialVector free = ForceTorqueSensor::reading_S(p, p.tool_mass, p.tool_com_S, SpatialVector::Zero(), X_WE,
                                                            kGravity, SpatialVector::Zero());
    EXPECT_NEAR(sensor.contact_wrench_W(free, X_WE, kGravity).norm(), 0.0, 1e-12);
    EXPECT_GT(free.head<3>().norm(), 7.0);  // it did read the weight
    const SpatialVector pushing = ForceTorqueSensor::reading_S(p, p.tool_mass, p.tool_com_S, F_int_W, X_WE, kGravity,
                                                               SpatialVector::Zero());
    EXPECT_NEAR((sensor.contact_wrench_W(pushing, X_WE, kGravity) - F_int_W).norm(), 0.0, 1e-11);
  }
}

TEST(ForceTorqueSensor, TaringRemovesTheOffsetAndAHeavierToolShowsAsItsExtraWeight) {
  ForceTorqueSensorParams p = turned_mount();
  p.tool_mass = 0.5;
  p.tool_com_S = Eigen::Vector3d(0.0, 0.0, 0.08);
  SpatialVector offset;
  offset << 3.0, -2.0, 1.5, 0.2, -0.1, 0.05;
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity(), B = Eigen::Isometry3d::Identity();
  B.linear() = so3_exp(Eigen::Vector3d(0.7, -1.1, 0.4));
  const auto read = [&](double true_mass, const Eigen::Isometry3d& X) {
    return ForceTorqueSensor::reading_S(p, true_mass, p.tool_com_S, SpatialVector::Zero(), X, kGravity, offset);
  };
  // the tool known: tared at A, nothing at B either
  ForceTorqueSensor known(p);
  EXPECT_GT(known.contact_wrench_W(read(p.tool_mass, A), A, kGravity).norm(), 1.0);  // untared: the offset shows
  known.tare(read(p.tool_mass, A), A, kGravity);
  EXPECT_NEAR((known.offset() - offset).norm(), 0.0, 1e-12);
  EXPECT_NEAR(known.contact_wrench_W(read(p.tool_mass, B), B, kGravity).norm(), 0.0, 1e-12);
  // the tool's mass unknown (0): tared at A, the weight's change shows at B
  ForceTorqueSensorParams unknown = p;
  unknown.tool_mass = 0.0;
  ForceTorqueSensor blind(unknown);
  blind.tare(read(p.tool_mass, A), A, kGravity);
  EXPECT_NEAR(blind.contact_wrench_W(read(p.tool_mass, A), A, kGravity).norm(), 0.0, 1e-12);
  EXPECT_GT(blind.contact_wrench_W(read(p.tool_mass, B), B, kGravity).head<3>().norm(), 1.0);
  // a tool twice as heavy as believed, at rest at B: F_int = the extra weight pressing down,
  // f = -(m_true - m) g_W = (0, 0, +4.905) N
  const SpatialVector heavy = known.contact_wrench_W(read(2.0 * p.tool_mass, B), B, kGravity);
  EXPECT_NEAR((heavy.head<3>() - Eigen::Vector3d(0.0, 0.0, 0.5 * 9.81)).norm(), 0.0, 1e-12);
}

TEST(ForceTorqueSensor, ParametersAreValidated) {
  ForceTorqueSensorParams p;
  p.sign = 0;
  p.tool_mass = -1.0;
  p.X_ES.linear() = 2.0 * Eigen::Matrix3d::Identity();
  std::string all;
  for (const auto& e : p.validate("sensor.")) all += e.message() + "\n";
  for (const char* field : {"sensor.sign", "sensor.tool_mass", "sensor.mount"}) {
    EXPECT_NE(all.find(field), std::string::npos) << field << "\n" << all;
  }
}

}  // namespace
}  // namespace impctl
