// The robot models checked against each other and against calculus.
//
// Three implementations of the same equations: the planar arm's closed forms
// (PlanarTwoLinkModel), Orocos KDL on a URDF (impctl::kdl) and MuJoCo on an MJCF
// (impctl::mujoco). On the paper's two-link arm all three must agree; on the 7-joint Panda, KDL
// and MuJoCo. Independently of any library: J against finite differences of the pose, Jdot qdot
// against finite differences of J, H symmetric positive definite, and the Coriolis terms against
// H through the power balance qdot^T h = 1/2 qdot^T Hdot qdot (no gravity). Then the pitfalls
// docs/robots.md lists (armature, the root link, the segment number) and the loaders' errors.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/mujoco/mujoco_robot_model.hpp"
#include "impctl/robot/planar_two_link_model.hpp"
#include "impctl/robot/payload.hpp"
#include "impctl/robot/scaled_dynamics.hpp"
#include "impctl/robot/task_axes.hpp"
#include "impctl/robot/task_space_inertia.hpp"
#include "model_text.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

using test::kFiniteDifferenceTol;
using test::kModelAgreementTol;
using test::kMujocoInertiaRelTol;

std::string model_path(const std::string& name) { return std::string(IMPCTL_SOURCE_DIR) + "/models/" + name; }

using test::read_text;
using test::replace_all;
using test::write_temp;

std::unique_ptr<RobotModel> kdl_model(const std::string& urdf_path, const std::string& tip,
                                      std::optional<Eigen::Vector3d> gravity = std::nullopt,
                                      std::vector<double> armature = {}) {
  kdl::KdlLoadOptions o;
  o.tip_link = tip;
  o.gravity_W = gravity;
  o.armature = std::move(armature);
  auto r = kdl::load_urdf(urdf_path, o);
  for (const auto& e : r.errors) ADD_FAILURE() << e.message();
  return std::move(r.model);
}

std::unique_ptr<RobotModel> mujoco_model(const std::string& mjcf_path, const std::string& site,
                                         std::optional<Eigen::Vector3d> gravity = std::nullopt) {
  mujoco::MujocoLoadOptions o;
  o.site = site;
  o.gravity_W = gravity;
  auto r = mujoco::load_mjcf(mjcf_path, o);
  for (const auto& e : r.errors) ADD_FAILURE() << e.message();
  return std::move(r.model);
}

struct State {
  JointVector q, qdot;
};

/// seeded: q uniform within the joint limits (or [-pi, pi] where unlimited), qdot in [-2, 2]
std::vector<State> random_states(const RobotModel& model, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<State> out;
  for (int k = 0; k < count; ++k) {
    State s{JointVector(model.joint_count()), JointVector(model.joint_count())};
    for (int i = 0; i < model.joint_count(); ++i) {
      const JointInfo& j = model.joints()[static_cast<std::size_t>(i)];
      const double lo = std::isfinite(j.position_min) ? j.position_min : -M_PI;
      const double hi = std::isfinite(j.position_max) ? j.position_max : M_PI;
      s.q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
      s.qdot(i) = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    }
    out.push_back(s);
  }
  return out;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

/// every term of two datas, absolute tolerances for kinematics and for dynamics
void expect_same_terms(const RobotData& a, const RobotData& b, double kinematics_tol, double dynamics_rel_tol,
                       const std::string& what) {
  EXPECT_LE(max_abs(a.X_WE.translation() - b.X_WE.translation()), kinematics_tol) << what << ": p_WE";
  EXPECT_LE(max_abs(a.X_WE.linear() - b.X_WE.linear()), kinematics_tol) << what << ": R_WE";
  EXPECT_LE(max_abs(a.J_WE - b.J_WE), kinematics_tol) << what << ": J_WE";
  EXPECT_LE(max_abs(a.V_WE - b.V_WE), kinematics_tol) << what << ": V_WE";
  EXPECT_LE(max_abs(a.Jdot_qdot_WE - b.Jdot_qdot_WE), kinematics_tol) << what << ": Jdot qdot";
  EXPECT_LE(max_abs(a.H - b.H), dynamics_rel_tol * std::max(1.0, max_abs(a.H))) << what << ": H";
  EXPECT_LE(max_abs(a.h - b.h), dynamics_rel_tol * std::max(1.0, max_abs(a.h))) << what << ": h";
}

void expect_models_agree(const RobotModel& a, const RobotModel& b, int states, double kinematics_tol,
                         double dynamics_rel_tol) {
  ASSERT_EQ(a.joint_count(), b.joint_count());
  RobotData da = a.make_data(), db = b.make_data();
  int k = 0;
  // the largest differences seen, printed: the numbers docs/robots.md quotes
  double kinematics = 0.0, inertia = 0.0, bias = 0.0;
  for (const State& s : random_states(a, states, 20261213)) {
    a.compute(s.q, s.qdot, da);
    b.compute(s.q, s.qdot, db);
    expect_same_terms(da, db, kinematics_tol, dynamics_rel_tol,
                      a.source() + " vs " + b.source() + ", state " + std::to_string(k++));
    kinematics = std::max({kinematics, max_abs(da.X_WE.matrix() - db.X_WE.matrix()), max_abs(da.J_WE - db.J_WE),
                           max_abs(da.Jdot_qdot_WE - db.Jdot_qdot_WE)});
    inertia = std::max(inertia, max_abs(da.H - db.H) / max_abs(da.H));
    bias = std::max(bias, max_abs(da.h - db.h) / std::max(1.0, max_abs(da.h)));
  }
  std::printf("%s vs %s over %d states: pose, J, Jdot qdot within %.1e; H within %.1e, h within %.1e relative\n",
              a.source().c_str(), b.source().c_str(), states, kinematics, inertia, bias);
}

PlanarTwoLinkParams paper_arm(double gravity_y = 0.0) {
  PlanarTwoLinkParams p;  // the defaults are the paper's arm (0.4 m, 0.3 m, 8 kg, 5 kg, 4 kg)
  p.gravity = Eigen::Vector2d(0.0, gravity_y);
  return p;
}

// --- three implementations agree

TEST(RobotModels, TwoLinkClosedFormsKdlAndMujocoAgree) {
  const PlanarTwoLinkModel analytic(paper_arm());
  const auto kdl = kdl_model(model_path("two_link.urdf"), "tip");
  const auto mj = mujoco_model(model_path("two_link.xml"), "tip");
  ASSERT_TRUE(kdl && mj);
  expect_models_agree(analytic, *kdl, 25, kModelAgreementTol, kModelAgreementTol);
  expect_models_agree(analytic, *mj, 25, kModelAgreementTol, kModelAgreementTol);
}

TEST(RobotModels, TwoLinkAgreesWithGravityInThePlane) {
  // the arm standing in a vertical plane: gravity along -y, where it loads the joints
  const PlanarTwoLinkModel analytic(paper_arm(-9.81));
  const auto kdl = kdl_model(model_path("two_link.urdf"), "tip", Eigen::Vector3d(0.0, -9.81, 0.0));
  const auto mj = mujoco_model(model_path("two_link.xml"), "tip", Eigen::Vector3d(0.0, -9.81, 0.0));
  ASSERT_TRUE(kdl && mj);
  expect_models_agree(analytic, *kdl, 25, kModelAgreementTol, kModelAgreementTol);
  expect_models_agree(analytic, *mj, 25, kModelAgreementTol, kModelAgreementTol);
  // and gravity does load them: h(q, 0) is not zero
  RobotData d = analytic.make_data();
  analytic.compute(JointVector::Zero(2), JointVector::Zero(2), d);
  EXPECT_GT(d.h.norm(), 10.0);
}

TEST(RobotModels, PandaKdlAndMujocoAgree) {
  const auto kdl = kdl_model(model_path("panda.urdf"), "panda_link8");
  const auto mj = mujoco_model(model_path("panda.xml"), "panda_link8");
  ASSERT_TRUE(kdl && mj);
  EXPECT_EQ(kdl->joint_count(), 7);
  expect_models_agree(*kdl, *mj, 25, kModelAgreementTol, kMujocoInertiaRelTol);
}

TEST(RobotModels, Ur5eAndIiwaKdlAndMujocoAgree) {
  // the UR5e's inertia tensors are full: MuJoCo's diagonalisation leaves H within
  // kMujocoInertiaRelTol, as on the Panda; the iiwa's are diagonal in the links' frames, so
  // nothing is diagonalised and the two agree to roundoff
  const struct {
    const char* name;
    const char* flange;
    int joints;
    double dynamics_tol;
  } arms[] = {{"ur5e", "tool0", 6, kMujocoInertiaRelTol}, {"iiwa14", "iiwa_flange", 7, kModelAgreementTol}};
  for (const auto& arm : arms) {
    const auto kdl = kdl_model(model_path(std::string(arm.name) + ".urdf"), arm.flange);
    const auto mj = mujoco_model(model_path(std::string(arm.name) + ".xml"), arm.flange);
    ASSERT_TRUE(kdl && mj) << arm.name;
    EXPECT_EQ(kdl->joint_count(), arm.joints) << arm.name;
    expect_models_agree(*kdl, *mj, 25, kModelAgreementTol, arm.dynamics_tol);
  }
}

TEST(RobotModels, Ur5eAndIiwaFlangesAtZeroAreWhereTheirMakersPutThem) {
  // UR5e, q = 0 (standard DH): the arm stretched along -x, the flange at (a2 + a3, -(d4 + d6), d1 - d5)
  for (const auto& model : {kdl_model(model_path("ur5e.urdf"), "tool0"), mujoco_model(model_path("ur5e.xml"), "tool0")}) {
    ASSERT_TRUE(model);
    RobotData d = model->make_data();
    model->compute_kinematics(JointVector::Zero(6), d);
    EXPECT_NEAR(d.X_WE.translation().x(), -0.425 - 0.3922, 1e-12);
    EXPECT_NEAR(d.X_WE.translation().y(), -(0.1333 + 0.0996), 1e-12);
    EXPECT_NEAR(d.X_WE.translation().z(), 0.1625 - 0.0997, 1e-12);
    EXPECT_NEAR(d.X_WE.linear()(1, 2), -1.0, 1e-12);  // the flange faces -y
  }
  // iiwa 14, q = 0: upright, the flange 0.36 + 0.42 + 0.40 + 0.126 m above the base, facing up
  for (const auto& model :
       {kdl_model(model_path("iiwa14.urdf"), "iiwa_flange"), mujoco_model(model_path("iiwa14.xml"), "iiwa_flange")}) {
    ASSERT_TRUE(model);
    RobotData d = model->make_data();
    model->compute_kinematics(JointVector::Zero(7), d);
    EXPECT_NEAR(d.X_WE.translation().norm() - d.X_WE.translation().z(), 0.0, 1e-12);
    EXPECT_NEAR(d.X_WE.translation().z(), 1.306, 1e-12);
    EXPECT_NEAR(d.X_WE.linear()(2, 2), 1.0, 1e-12);
  }
}

/// the Panda with its link inertias' off-diagonal terms set to zero, as URDF and MJCF
std::pair<std::string, std::string> diagonal_inertia_panda() {
  std::string urdf = read_text(model_path("panda.urdf"));
  for (const char* product : {"ixy", "ixz", "iyz"}) {
    urdf = test::edit_attribute(urdf, product, [](const std::string&) { return std::string("0"); });
  }
  // fullinertia="ixx iyy izz ixy ixz iyz": keep the first three
  const std::string mjcf = test::edit_attribute(read_text(model_path("panda.xml")), "fullinertia", [](const std::string& v) {
    std::stringstream in(v);
    std::string ixx, iyy, izz;
    in >> ixx >> iyy >> izz;
    return ixx + " " + iyy + " " + izz + " 0 0 0";
  });
  return {write_temp("panda_diagonal.urdf", urdf), write_temp("panda_diagonal.xml", mjcf)};
}

TEST(RobotModels, PandaWithDiagonalInertiasAgreesToRoundoff) {
  // where KDL and MuJoCo differ on the Panda (kMujocoInertiaRelTol), the reason is MuJoCo's
  // rebuilt inertia tensors: with diagonal ones (nothing to diagonalise) they agree to roundoff
  const auto [urdf, mjcf] = diagonal_inertia_panda();
  const auto kdl = kdl_model(urdf, "panda_link8");
  const auto mj = mujoco_model(mjcf, "panda_link8");
  ASSERT_TRUE(kdl && mj);
  expect_models_agree(*kdl, *mj, 25, kModelAgreementTol, kModelAgreementTol);
}

TEST(RobotModels, PandaFlangeAtZeroIsWhereTheDrawingsPutIt) {
  // q = 0: the arm upright; the flange at x = a4 + a7... = 0.088 m, z = 0.333 + 0.316 + 0.384 - 0.107 m
  // (Franka's kinematic table: d1, d3, d5, the flange offset pointing down after joint 7)
  for (const auto& model : {kdl_model(model_path("panda.urdf"), "panda_link8"), mujoco_model(model_path("panda.xml"), "panda_link8")}) {
    ASSERT_TRUE(model);
    RobotData d = model->make_data();
    model->compute_kinematics(JointVector::Zero(7), d);
    EXPECT_NEAR(d.X_WE.translation().x(), 0.088, 1e-12);
    EXPECT_NEAR(d.X_WE.translation().y(), 0.0, 1e-12);
    EXPECT_NEAR(d.X_WE.translation().z(), 0.926, 1e-12);
    // the flange's z axis points down
    EXPECT_NEAR(d.X_WE.linear()(2, 2), -1.0, 1e-12);
  }
}

/// a hinge about z, a slide along the turning x axis, a hinge about y: as URDF and MJCF. The
/// prismatic branches of both adapters, which the Panda and the two-link arm do not reach; the
/// slide's axis turns with the first hinge, so its Jdot qdot term is not zero
std::pair<std::string, std::string> slide_and_hinges() {
  const std::string urdf = R"(<robot name="slide_arm"><link name="base"/>
    <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/>
      <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="50" velocity="2"/></joint>
    <link name="upper"><inertial><origin xyz="0.05 0.02 0"/><mass value="2"/>
      <inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.001" ixz="0" iyz="0.002"/></inertial></link>
    <joint name="slide" type="prismatic"><parent link="upper"/><child link="carriage"/><origin xyz="0.1 0 0.05"/>
      <axis xyz="1 0 0"/><limit lower="-0.05" upper="0.4" effort="200" velocity="1"/></joint>
    <link name="carriage"><inertial><origin xyz="0.15 0 0"/><mass value="3"/>
      <inertia ixx="0.002" iyy="0.015" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="elbow" type="revolute"><parent link="carriage"/><child link="fore"/><origin xyz="0.3 0 0"/>
      <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="30" velocity="2"/></joint>
    <link name="fore"><inertial><origin xyz="0.1 0 0.01"/><mass value="1"/>
      <inertia ixx="0.001" iyy="0.004" izz="0.004" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="flange" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
    <link name="tool"/></robot>)";
  const std::string mjcf = R"(<mujoco><compiler inertiafromgeom="false"/><worldbody>
    <body name="upper" pos="0 0 0.1"><joint name="shoulder" type="hinge" axis="0 0 1" range="-3 3" limited="true"/>
      <inertial pos="0.05 0.02 0" mass="2" fullinertia="0.02 0.03 0.04 0.001 0 0.002"/>
      <body name="carriage" pos="0.1 0 0.05"><joint name="slide" type="slide" axis="1 0 0" range="-0.05 0.4" limited="true"/>
        <inertial pos="0.15 0 0" mass="3" diaginertia="0.002 0.015 0.015"/>
        <body name="fore" pos="0.3 0 0"><joint name="elbow" type="hinge" axis="0 1 0" range="-3 3" limited="true"/>
          <inertial pos="0.1 0 0.01" mass="1" diaginertia="0.001 0.004 0.004"/>
          <site name="tool" pos="0.2 0 0"/></body></body></body></worldbody></mujoco>)";
  return {write_temp("slide_arm.urdf", urdf), write_temp("slide_arm.xml", mjcf)};
}

TEST(RobotModels, ASlideJointUnderTwoHingesAgrees) {
  const auto [urdf, mjcf] = slide_and_hinges();
  const auto kdl = kdl_model(urdf, "tool");
  const auto mj = mujoco_model(mjcf, "tool");
  ASSERT_TRUE(kdl && mj);
  EXPECT_EQ(kdl->joints()[1].type, JointType::kPrismatic);
  EXPECT_EQ(mj->joints()[1].type, JointType::kPrismatic);
  EXPECT_EQ(mj->joints()[2].type, JointType::kRevolute);
  expect_models_agree(*kdl, *mj, 25, kModelAgreementTol, kMujocoInertiaRelTol);
}

// --- calculus, for every model

struct NamedModel {
  std::string name;
  std::shared_ptr<RobotModel> model;
};

std::vector<NamedModel> all_models() {
  return {{"analytic two-link", std::make_shared<PlanarTwoLinkModel>(paper_arm(-9.81))},
          {"KDL two-link", kdl_model(model_path("two_link.urdf"), "tip")},
          {"MuJoCo two-link", mujoco_model(model_path("two_link.xml"), "tip")},
          {"KDL Panda", kdl_model(model_path("panda.urdf"), "panda_link8")},
          {"MuJoCo Panda", mujoco_model(model_path("panda.xml"), "panda_link8")},
          {"KDL slide arm", kdl_model(slide_and_hinges().first, "tool")},
          {"MuJoCo slide arm", mujoco_model(slide_and_hinges().second, "tool")},
          {"KDL UR5e", kdl_model(model_path("ur5e.urdf"), "tool0")},
          {"MuJoCo UR5e", mujoco_model(model_path("ur5e.xml"), "tool0")},
          {"KDL iiwa 14", kdl_model(model_path("iiwa14.urdf"), "iiwa_flange")},
          {"MuJoCo iiwa 14", mujoco_model(model_path("iiwa14.xml"), "iiwa_flange")}};
}

/// the rotation vector of R (log map), for the finite differences of the orientation
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

TEST(RobotModels, JacobianIsTheDerivativeOfThePose) {
  const double step = 1e-6;
  for (const NamedModel& m : all_models()) {
    ASSERT_TRUE(m.model) << m.name;
    RobotData d = m.model->make_data(), plus = m.model->make_data(), minus = m.model->make_data();
    for (const State& s : random_states(*m.model, 5, 7)) {
      m.model->compute_kinematics(s.q, d);
      for (int i = 0; i < m.model->joint_count(); ++i) {
        JointVector qp = s.q, qm = s.q;
        qp(i) += step;
        qm(i) -= step;
        m.model->compute_kinematics(qp, plus);
        m.model->compute_kinematics(qm, minus);
        const Eigen::Vector3d v = (plus.X_WE.translation() - minus.X_WE.translation()) / (2.0 * step);
        // R(q + h) R(q - h)^T = exp([w] 2h): the angular velocity column, in W
        const Eigen::Vector3d w = rotation_vector(plus.X_WE.linear() * minus.X_WE.linear().transpose()) / (2.0 * step);
        EXPECT_LE((v - d.J_WE.col(i).head<3>()).cwiseAbs().maxCoeff(), kFiniteDifferenceTol) << m.name << " joint " << i;
        EXPECT_LE((w - d.J_WE.col(i).tail<3>()).cwiseAbs().maxCoeff(), kFiniteDifferenceTol) << m.name << " joint " << i;
      }
    }
  }
}

TEST(RobotModels, JdotQdotIsTheJacobiansRateAlongQdot) {
  // d/dt J(q(t)) qdot at t = 0 for q(t) = q + t qdot: central differences of J along qdot
  const double step = 1e-6;
  for (const NamedModel& m : all_models()) {
    ASSERT_TRUE(m.model) << m.name;
    RobotData d = m.model->make_data(), plus = m.model->make_data(), minus = m.model->make_data();
    for (const State& s : random_states(*m.model, 5, 11)) {
      m.model->compute(s.q, s.qdot, d);
      m.model->compute_kinematics(s.q + step * s.qdot, plus);
      m.model->compute_kinematics(s.q - step * s.qdot, minus);
      const SpatialVector fd = (plus.J_WE - minus.J_WE) / (2.0 * step) * s.qdot;
      EXPECT_LE((fd - d.Jdot_qdot_WE).cwiseAbs().maxCoeff(), kFiniteDifferenceTol) << m.name;
      EXPECT_GT(d.Jdot_qdot_WE.norm(), 1e-3) << m.name << ": a moving arm has a velocity-dependent acceleration";
    }
  }
}

// compute_motion (pose, J, V, Jdot qdot without H and h: a joint reference's feed-forward) gives
// compute's numbers for those terms, for every backend and with a tool on the flange
TEST(RobotModels, ComputeMotionIsComputeWithoutTheDynamics) {
  std::vector<NamedModel> models = all_models();
  PayloadParams tool;
  tool.mass = 1.5;
  tool.com_E = Eigen::Vector3d(0.01, -0.02, 0.05);
  tool.inertia_E = 0.003 * Eigen::Matrix3d::Identity();
  models.push_back({"KDL Panda with a tool", std::make_shared<RobotWithPayload>(models[3].model, tool)});
  models.push_back({"KDL Panda believed 1.3 times as heavy",
                    std::make_shared<RobotWithScaledDynamics>(models[3].model, 1.3)});
  models.push_back({"KDL Panda with a tool, its inertia believed 0.8 times",
                    std::make_shared<RobotWithScaledDynamics>(models.end()[-2].model, 0.8,
                                                              RobotWithScaledDynamics::Terms::kInertial)});
  for (const NamedModel& m : models) {
    ASSERT_TRUE(m.model) << m.name;
    RobotData full = m.model->make_data(), motion = m.model->make_data();
    for (const State& s : random_states(*m.model, 5, 13)) {
      m.model->compute(s.q, s.qdot, full);
      m.model->compute_motion(s.q, s.qdot, motion);
      EXPECT_EQ(motion.X_WE.matrix(), full.X_WE.matrix()) << m.name;
      EXPECT_EQ(motion.J_WE, full.J_WE) << m.name;
      EXPECT_EQ(motion.V_WE, full.V_WE) << m.name;
      EXPECT_EQ(motion.Jdot_qdot_WE, full.Jdot_qdot_WE) << m.name;
      EXPECT_FALSE(motion.dynamics_valid) << m.name;
    }
  }
}

// controller_model.mass_scale: every mass and inertia times s. Checked against arms whose
// parameters were scaled at the source: the closed forms with the three masses times s (the radii
// of gyration are ratios, so the inertias follow), and a Panda URDF whose every <mass> and
// <inertia> was multiplied by s, its tool too, through KDL; the kinematics are untouched.
TEST(RobotModels, ScaledDynamicsIsTheArmWithEveryMassScaled) {
  const double s = 1.7;
  PlanarTwoLinkParams heavy = paper_arm(-9.81);
  heavy.link1_mass *= s;
  heavy.link2_mass *= s;
  heavy.end_mass *= s;
  const RobotWithScaledDynamics scaled_planar(std::make_shared<PlanarTwoLinkModel>(paper_arm(-9.81)), s);
  expect_models_agree(scaled_planar, PlanarTwoLinkModel(heavy), 20, 1e-15, 1e-13);

  std::ifstream in(model_path("panda.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::regex number_attribute(R"(((?:value|ixx|iyy|izz|ixy|ixz|iyz)=")([^"]+)("))");
  const std::regex inertial_tag(R"(<(mass|inertia) [^>]*>)");
  std::string scaled_text;
  std::sregex_iterator it(urdf.begin(), urdf.end(), inertial_tag), end;
  std::size_t last = 0;
  int tags = 0;
  for (; it != end; ++it, ++tags) {
    scaled_text += urdf.substr(last, static_cast<std::size_t>(it->position()) - last);
    std::string tag = it->str(), out;
    std::sregex_iterator a(tag.begin(), tag.end(), number_attribute);
    std::size_t at = 0;
    for (; a != std::sregex_iterator(); ++a) {
      out += tag.substr(at, static_cast<std::size_t>(a->position()) - at);
      char value[64];
      std::snprintf(value, sizeof value, "%.17g", s * std::stod((*a)[2].str()));
      out += (*a)[1].str() + value + (*a)[3].str();
      at = static_cast<std::size_t>(a->position() + a->length());
    }
    scaled_text += out + tag.substr(at);
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  scaled_text += urdf.substr(last);
  ASSERT_GE(tags, 14);  // a <mass> and an <inertia> for each of the 7 moving links
  const std::string scaled_path = testing::TempDir() + "/panda_scaled_masses.urdf";
  std::ofstream(scaled_path) << scaled_text;

  PayloadParams tool, heavy_tool;
  tool.mass = 1.0;
  tool.com_E = Eigen::Vector3d(0.0, 0.0, 0.05);
  tool.inertia_E = 0.002 * Eigen::Matrix3d::Identity();
  heavy_tool = tool;
  heavy_tool.mass *= s;
  heavy_tool.inertia_E *= s;
  const std::shared_ptr<const RobotModel> panda = kdl_model(model_path("panda.urdf"), "panda_link8");
  const std::shared_ptr<const RobotModel> heavy_panda = kdl_model(scaled_path, "panda_link8");
  ASSERT_TRUE(panda && heavy_panda);
  const RobotWithScaledDynamics scaled_panda(std::make_shared<RobotWithPayload>(panda, tool), s);
  expect_models_agree(scaled_panda, RobotWithPayload(heavy_panda, heavy_tool), 20, 1e-15, 1e-12);
  EXPECT_NEAR(scaled_panda.bodies().back().mass, s * tool.mass, 1e-15);

  // the inertia alone (controller_model.inertia_scale): the heavy arm's H and velocity terms, the
  // light arm's gravity, h_s = (h_heavy - g_heavy) + g
  const RobotWithPayload light(panda, tool), heavy_arm(heavy_panda, heavy_tool);
  const RobotWithScaledDynamics inertial(std::make_shared<RobotWithPayload>(panda, tool), s,
                                         RobotWithScaledDynamics::Terms::kInertial);
  RobotData di = inertial.make_data(), dh = heavy_arm.make_data(), dh0 = heavy_arm.make_data(), dl0 = light.make_data();
  for (const State& st : random_states(inertial, 20, 5)) {
    inertial.compute(st.q, st.qdot, di);
    heavy_arm.compute(st.q, st.qdot, dh);
    heavy_arm.compute(st.q, JointVector::Zero(7), dh0);
    light.compute(st.q, JointVector::Zero(7), dl0);
    const JointVector want = dh.h - dh0.h + dl0.h;
    EXPECT_LE(max_abs(di.H - dh.H), 1e-12 * max_abs(dh.H));
    EXPECT_LE(max_abs(di.h - want), 1e-12 * std::max(1.0, max_abs(want)));
    EXPECT_LE(max_abs(di.J_WE - dh.J_WE), 1e-15);
    EXPECT_GT(max_abs(di.h - dh.h), 1.0);  // gravity differs: the Panda's g is tens of N m
  }
  EXPECT_THROW(RobotWithScaledDynamics(panda, 0.0), std::invalid_argument);
  EXPECT_THROW(RobotWithScaledDynamics(panda, std::nan("")), std::invalid_argument);
}

// the wrappers (robot_model_wrapper.hpp): a null base is named by the wrapper that was given it;
// the kinematics, frames, gravity and joints are the base's, bit for bit
TEST(RobotModels, AWrapperHasItsBasesKinematicsAndNamesANullBase) {
  const auto named = [](auto make) {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(named([] { RobotWithPayload(nullptr, PayloadParams{}); }), "RobotWithPayload: no base model");
  EXPECT_EQ(named([] { RobotWithScaledDynamics(nullptr, 2.0); }), "RobotWithScaledDynamics: no base model");
  const std::shared_ptr<const RobotModel> panda = kdl_model(model_path("panda.urdf"), "panda_link8");
  ASSERT_TRUE(panda);
  PayloadParams tool;
  tool.mass = 2.0;
  const RobotWithPayload with_tool(panda, tool);
  const RobotWithScaledDynamics scaled(panda, 1.5);
  for (const RobotModelWrapper* w : {static_cast<const RobotModelWrapper*>(&with_tool),
                                     static_cast<const RobotModelWrapper*>(&scaled)}) {
    EXPECT_EQ(&w->base(), panda.get());
    EXPECT_EQ(w->joints().size(), panda->joints().size());
    EXPECT_EQ(w->tip_frame(), panda->tip_frame());
    EXPECT_EQ(w->gravity_W(), panda->gravity_W());
    RobotData a = w->make_data(), b = panda->make_data();
    for (const State& st : random_states(*panda, 5, 17)) {
      w->compute_kinematics(st.q, a);
      panda->compute_kinematics(st.q, b);
      EXPECT_EQ(a.X_WE.matrix(), b.X_WE.matrix());
      EXPECT_EQ(a.J_WE, b.J_WE);
      w->compute(st.q, st.qdot, a);
      panda->compute(st.q, st.qdot, b);
      EXPECT_EQ(a.V_WE, b.V_WE);
      EXPECT_EQ(a.Jdot_qdot_WE, b.Jdot_qdot_WE);
      EXPECT_GT(max_abs(a.H - b.H), 1e-3);  // and the dynamics are its own
    }
  }
  EXPECT_EQ(with_tool.source(), panda->source() + " with a payload");
  EXPECT_EQ(scaled.source(), panda->source() + " with its masses scaled");
}

TEST(RobotModels, InertiaIsSymmetricPositiveDefinite) {
  for (const NamedModel& m : all_models()) {
    ASSERT_TRUE(m.model) << m.name;
    RobotData d = m.model->make_data();
    for (const State& s : random_states(*m.model, 10, 3)) {
      m.model->compute(s.q, s.qdot, d);
      EXPECT_LE(max_abs(d.H - d.H.transpose()), kModelAgreementTol) << m.name;
      EXPECT_EQ(Eigen::LLT<JointMatrix>(d.H).info(), Eigen::Success) << m.name;
    }
  }
}

TEST(RobotModels, CoriolisTermsDoNoWork) {
  // with no gravity, H qddot + C qdot = tau and Hdot - 2C skew-symmetric give the power balance
  // qdot^T h(q, qdot) = 1/2 qdot^T Hdot qdot; Hdot by central differences along qdot. This ties h
  // to H without either library's Coriolis code.
  const double step = 1e-6;
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const std::vector<NamedModel> models = {
      {"analytic two-link", std::make_shared<PlanarTwoLinkModel>(paper_arm())},
      {"KDL Panda", kdl_model(model_path("panda.urdf"), "panda_link8", none)},
      {"MuJoCo Panda", mujoco_model(model_path("panda.xml"), "panda_link8", none)}};
  for (const NamedModel& m : models) {
    ASSERT_TRUE(m.model) << m.name;
    RobotData d = m.model->make_data(), plus = m.model->make_data(), minus = m.model->make_data();
    for (const State& s : random_states(*m.model, 5, 5)) {
      m.model->compute(s.q, s.qdot, d);
      m.model->compute(s.q + step * s.qdot, s.qdot, plus);
      m.model->compute(s.q - step * s.qdot, s.qdot, minus);
      const JointMatrix h_dot = (plus.H - minus.H) / (2.0 * step);
      const double power = s.qdot.dot(d.h), balance = 0.5 * s.qdot.dot(h_dot * s.qdot);
      EXPECT_NEAR(power, balance, kFiniteDifferenceTol * std::max(1.0, std::abs(balance))) << m.name;
      EXPECT_GT(std::abs(power) + std::abs(d.h.norm()), 1e-3) << m.name << ": the terms are not all zero";
    }
  }
}

// --- the pitfalls of docs/robots.md

TEST(KdlPitfalls, ArmatureIsNotInAUrdf) {
  // an MJCF's joint armature enters MuJoCo's H; a URDF has no field for it, so KDL's H lacks it
  // until the loader is told (KdlLoadOptions::armature)
  const std::string mjcf = replace_all(read_text(model_path("panda.xml")), "<joint ", R"(<joint armature="0.1" )");
  const auto mj = mujoco_model(write_temp("panda_armature.xml", mjcf), "panda_link8");
  const auto bare = kdl_model(model_path("panda.urdf"), "panda_link8");
  const auto with = kdl_model(model_path("panda.urdf"), "panda_link8", std::nullopt, std::vector<double>(7, 0.1));
  ASSERT_TRUE(mj && bare && with);
  RobotData dm = mj->make_data(), db = bare->make_data(), dw = with->make_data();
  for (const State& s : random_states(*mj, 5, 17)) {
    mj->compute(s.q, s.qdot, dm);
    bare->compute(s.q, s.qdot, db);
    with->compute(s.q, s.qdot, dw);
    EXPECT_NEAR(max_abs(dm.H - db.H - 0.1 * JointMatrix::Identity(7, 7)), 0.0, kMujocoInertiaRelTol * max_abs(dm.H));
    EXPECT_LE(max_abs(dm.H - dw.H), kMujocoInertiaRelTol * max_abs(dm.H));
  }
}

TEST(KdlPitfalls, TheBaseLinksInertiaDoesNotEnter) {
  // kdl_parser drops the root link's inertia; for a fixed base that is right (it never moves):
  // a heavy base changes nothing
  const std::string heavy = replace_all(
      read_text(model_path("panda.urdf")), R"(<link name="panda_link0"/>)",
      R"(<link name="panda_link0"><inertial><origin xyz="0.1 0 0.05" rpy="0 0 0"/><mass value="50"/>)"
      R"(<inertia ixx="2" iyy="2" izz="2" ixy="0" ixz="0" iyz="0"/></inertial></link>)");
  const auto a = kdl_model(model_path("panda.urdf"), "panda_link8");
  const auto b = kdl_model(write_temp("panda_heavy_base.urdf", heavy), "panda_link8");
  ASSERT_TRUE(a && b);
  expect_models_agree(*a, *b, 5, 0.0, 0.0);
}

TEST(KdlPitfalls, TheTipIsTheWholeChain) {
  // the solvers run to the last segment (segment number -1), the fixed flange included: the
  // flange's Jacobian is link 7's shifted by the 0.107 m offset, J_v8 = J_v7 - [p_8 - p_7]x J_w
  const auto link7 = kdl_model(model_path("panda.urdf"), "panda_link7");
  const auto link8 = kdl_model(model_path("panda.urdf"), "panda_link8");
  ASSERT_TRUE(link7 && link8);
  RobotData d7 = link7->make_data(), d8 = link8->make_data();
  for (const State& s : random_states(*link7, 5, 23)) {
    link7->compute_kinematics(s.q, d7);
    link8->compute_kinematics(s.q, d8);
    const Eigen::Vector3d r = d8.X_WE.translation() - d7.X_WE.translation();
    EXPECT_NEAR(r.norm(), 0.107, kModelAgreementTol);
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector3d w = d7.J_WE.col(i).tail<3>();
      const Eigen::Vector3d expected = d7.J_WE.col(i).head<3>() + w.cross(r);
      EXPECT_LE((d8.J_WE.col(i).head<3>() - expected).cwiseAbs().maxCoeff(), kModelAgreementTol);
    }
  }
}

TEST(KdlPitfalls, AChainFromAMidLinkHasItsJoints) {
  kdl::KdlLoadOptions o;
  o.base_link = "panda_link3";
  o.tip_link = "panda_link8";
  const auto r = kdl::load_urdf(model_path("panda.urdf"), o);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.model->joint_count(), 4);
  EXPECT_EQ(r.model->joints()[0].name, "panda_joint4");
  EXPECT_DOUBLE_EQ(r.model->joints()[0].position_max, -0.0698);
}

TEST(RobotModels, JointLimitsAndNamesComeFromTheFiles) {
  const auto kdl = kdl_model(model_path("panda.urdf"), "panda_link8");
  const auto mj = mujoco_model(model_path("panda.xml"), "panda_link8");
  ASSERT_TRUE(kdl && mj);
  for (int i = 0; i < 7; ++i) {
    const JointInfo &a = kdl->joints()[static_cast<std::size_t>(i)], &b = mj->joints()[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.name, "panda_joint" + std::to_string(i + 1));
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.position_min, b.position_min);
    EXPECT_EQ(a.position_max, b.position_max);
    EXPECT_EQ(a.effort_max, b.effort_max);  // URDF <limit effort>, MJCF motor ctrlrange
    EXPECT_EQ(a.effort_max, i < 4 ? 87.0 : 12.0);
    EXPECT_EQ(a.velocity_max, i < 4 ? 2.175 : 2.61);
  }
  // the two-link arm's joints are continuous: unlimited
  const auto two = kdl_model(model_path("two_link.urdf"), "tip");
  ASSERT_TRUE(two);
  EXPECT_TRUE(std::isinf(two->joints()[0].position_max));
  double mass = 0.0;
  for (const BodyInfo& b : two->bodies()) mass += b.mass;
  EXPECT_DOUBLE_EQ(mass, 8.0 + 5.0 + 4.0);
}

// --- the loaders' errors name the field, the value and what was expected

std::string joined(const ParamErrors& errors) {
  std::string s;
  for (const auto& e : errors) s += e.message() + "\n";
  return s;
}

TEST(RobotLoaders, KdlErrorsNameTheField) {
  kdl::KdlLoadOptions o;
  o.tip_link = "panda_link8";
  auto r = kdl::load_urdf("/nonexistent/arm.urdf", o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.model");
  EXPECT_EQ(r.errors[0].value, "/nonexistent/arm.urdf");

  o.tip_link = "panda_hand";
  r = kdl::load_urdf(model_path("panda.urdf"), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.tip");
  EXPECT_EQ(r.errors[0].value, "panda_hand");

  o.tip_link = "panda_link3";
  o.base_link = "panda_link5";
  r = kdl::load_urdf(model_path("panda.urdf"), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find("below the base link 'panda_link5'"), std::string::npos) << joined(r.errors);

  o = {};
  o.tip_link = "panda_link8";
  o.armature = {0.1, 0.1};
  r = kdl::load_urdf(model_path("panda.urdf"), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.armature");

  r = kdl::load_urdf_string("<robot name='x'><link name='a'/>", o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.model");
}

std::string chain_urdf(int joints, const std::string& type = "revolute") {
  std::string s = "<robot name='chain'><link name='l0'/>";
  for (int i = 1; i <= joints; ++i) {
    s += "<joint name='j" + std::to_string(i) + "' type='" + type + "'><parent link='l" + std::to_string(i - 1) +
         "'/><child link='l" + std::to_string(i) +
         "'/><origin xyz='0 0 0.1'/><axis xyz='0 1 0'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
         "<link name='l" + std::to_string(i) +
         "'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link>";
  }
  return s + "</robot>";
}

TEST(RobotLoaders, AChainLongerThanTheCapacityIsRefused) {
  kdl::KdlLoadOptions o;
  o.tip_link = "l" + std::to_string(kMaxJoints);
  EXPECT_TRUE(kdl::load_urdf_string(chain_urdf(kMaxJoints), o).ok());
  o.tip_link = "l" + std::to_string(kMaxJoints + 1);
  const auto r = kdl::load_urdf_string(chain_urdf(kMaxJoints + 1), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.tip");
  EXPECT_NE(r.errors[0].constraint.find(std::to_string(kMaxJoints + 1) + " moving joints"), std::string::npos);
}

TEST(RobotLoaders, ADataBeyondTheCapacityIsRefusedWhenMade) {
  EXPECT_NO_THROW((void)RobotData(kMaxJoints));
  EXPECT_THROW((void)RobotData(kMaxJoints + 1), std::invalid_argument);
  EXPECT_THROW((void)RobotData(0), std::invalid_argument);
}

TEST(RobotLoaders, AFloatingJointIsRefusedNotFrozen) {
  kdl::KdlLoadOptions o;
  o.tip_link = "l2";
  const auto r = kdl::load_urdf_string(chain_urdf(2, "floating"), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find("floating or planar"), std::string::npos) << joined(r.errors);
}

TEST(RobotLoaders, MujocoErrorsNameTheField) {
  mujoco::MujocoLoadOptions o;
  o.site = "tip";
  auto r = mujoco::load_mjcf("/nonexistent/arm.xml", o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.model");

  o.site = "flange";
  r = mujoco::load_mjcf(model_path("two_link.xml"), o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.site");
  EXPECT_NE(r.errors[0].constraint.find("its sites: tip"), std::string::npos) << joined(r.errors);

  // today's upstream MJCFs (MuJoCo Menagerie) choose an integrator that 2.2.2 does not know: read
  // without it, with a note naming it (a model's terms do not depend on it)
  std::string newer = read_text(model_path("two_link.xml"));
  newer.replace(newer.find("<default>"), 9, "<option integrator=\"implicitfast\"/><default>");
  o.site = "tip";
  r = mujoco::load_mjcf(write_temp("implicitfast.xml", newer), o, "robot.");
  ASSERT_TRUE(r.ok()) << joined(r.errors);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("integrator 'implicitfast'"), std::string::npos) << r.notes[0];
  o.site = "flange";

  const std::string floating = write_temp(
      "free_body.xml",
      "<mujoco><worldbody><body><freejoint/><geom size='0.1'/><site name='s'/></body></worldbody></mujoco>");
  o.site = "s";
  r = mujoco::load_mjcf(floating, o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(joined(r.errors).find("free or ball joint"), std::string::npos) << joined(r.errors);
}

// --- task axes and the task-space inertia

TEST(TaskAxes, ParseAndSelect) {
  EXPECT_EQ(TaskAxes::parse("x,y"), TaskAxes::planar_xy());
  EXPECT_EQ(TaskAxes::parse("x,y,z"), TaskAxes::translation());
  ASSERT_TRUE(TaskAxes::parse("z,rx"));
  EXPECT_EQ(TaskAxes::parse("z,rx")->row(1), 3);
  EXPECT_FALSE(TaskAxes::parse("z,rx")->translational_only());
  EXPECT_EQ(TaskAxes::parse("y,x")->to_string(), "y,x");
  EXPECT_FALSE(TaskAxes::parse("x,x"));
  EXPECT_FALSE(TaskAxes::parse("x,w"));
  EXPECT_FALSE(TaskAxes::parse(""));
  EXPECT_FALSE(TaskAxes::parse("x,"));
  SpatialVector v;
  v << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(TaskAxes::parse("rz,x")->select(v), (TaskVector(2) << 6, 1).finished());
}

TEST(TaskSpaceInertia, IsTheInverseOfTheMobilityAndItsAxesAreOrthonormal) {
  const PlanarTwoLinkModel arm(paper_arm());
  RobotData d = arm.make_data();
  JointVector q(2), qdot(2);
  q << 0.4, 1.2;
  qdot << 0.0, 0.0;
  arm.compute(q, qdot, d);
  const TaskSpaceInertia t = task_space_inertia(d, TaskAxes::planar_xy());
  // by hand: J is 2 x 2 and invertible here, so Lambda = J^-T H J^-1
  const Eigen::Matrix2d j = d.J_WE.topRows<2>();
  const Eigen::Matrix2d h = d.H;
  const Eigen::Matrix2d expected = j.inverse().transpose() * h * j.inverse();
  EXPECT_LE((t.lambda - expected).cwiseAbs().maxCoeff(), test::kNumericAbsTol * expected.norm());
  EXPECT_LE((t.principal_axes.transpose() * t.principal_axes - Eigen::Matrix2d::Identity()).norm(), kModelAgreementTol);
  EXPECT_GE(t.principal_values(0), t.principal_values(1));
  EXPECT_GT(t.inverse_condition, 0.0);
  // stretched out, the arm cannot move along its own line: the inertia that way is unbounded
  q << 0.4, 0.0;
  arm.compute(q, qdot, d);
  EXPECT_LT(task_space_inertia(d, TaskAxes::planar_xy()).inverse_condition, 1e-12);
}

std::string menagerie_iiwa() { return std::string(IMPCTL_SOURCE_DIR) + "/tests/models/menagerie_layout/iiwa14.xml"; }

TEST(PublishedModels, AMenagerieLayoutReadsAsTheSameRobot) {
  // default classes, collision primitives, position servos, a light, a camera, an integrator 2.2.2
  // lacks, visual meshes that are not there, a base welded to the world, a keyframe: the same iiwa
  // 14 as models/iiwa14.xml, to roundoff
  mujoco::MujocoLoadOptions o;
  o.site = "attachment_site";
  const auto r = mujoco::load_mjcf(menagerie_iiwa(), o, "robot.");
  ASSERT_TRUE(r.ok()) << joined(r.errors);
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_NE(r.notes[0].find("implicitfast"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[1].find("8 mesh file(s) are missing"), std::string::npos) << r.notes[1];
  ASSERT_EQ(r.poses.size(), 1u);
  EXPECT_EQ(r.poses[0].name, "home");
  EXPECT_DOUBLE_EQ(r.poses[0].q(3), -1.5708);
  EXPECT_EQ(r.model->joints()[0].effort_max, 320.0);  // the servo's force range, from its default class
  EXPECT_EQ(r.model->joints()[6].effort_max, 40.0);
  double moving = 0.0;
  for (const BodyInfo& b : r.model->bodies()) moving += b.mass;
  EXPECT_NEAR(moving, 25.61, 1e-12);  // links 1-7; the 5 kg base does not move
  const auto shipped = mujoco_model(model_path("iiwa14.xml"), "iiwa_flange");
  ASSERT_TRUE(shipped);
  expect_models_agree(*r.model, *shipped, 10, kModelAgreementTol, kModelAgreementTol);
}

TEST(PublishedModels, AMissingMeshThatDefinesMassIsAnErrorNamingIt) {
  // link 3 without its <inertial>: MuJoCo would take its mass from the missing mesh's volume
  std::string text = read_text(menagerie_iiwa());
  const std::size_t link3 = text.find("<body name=\"link3\"");
  const std::size_t from = text.find("<inertial", link3);
  text.erase(from, text.find("/>", from) + 2 - from);
  const std::string path = write_temp("menagerie_massless.xml", text);
  mujoco::MujocoLoadOptions o;
  o.site = "attachment_site";
  const auto r = mujoco::load_mjcf(path, o, "robot.");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors[0].field, "robot.model");
  EXPECT_NE(r.errors[0].constraint.find("link_3.obj"), std::string::npos) << joined(r.errors);
  EXPECT_NE(r.errors[0].constraint.find("body 'link3' takes its mass"), std::string::npos) << joined(r.errors);
}

TEST(PublishedModels, TheMovingMassLeavesOutLinksFixedToTheBase) {
  // Drake's layout: a root link, a fixed joint to a heavy link 0, then the arm
  const std::string urdf = replace_all(
      read_text(model_path("iiwa14.urdf")), R"(<link name="iiwa_link_0"/>)",
      R"(<link name="world_root"/><joint name="base_weld" type="fixed"><parent link="world_root"/>)"
      R"(<child link="iiwa_link_0"/></joint><link name="iiwa_link_0"><inertial><origin xyz="-0.1 0 0.07"/>)"
      R"(<mass value="5"/><inertia ixx="0.05" iyy="0.06" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>)");
  const auto heavy_base = kdl_model(write_temp("iiwa_heavy_base.urdf", urdf), "iiwa_flange");
  const auto plain = kdl_model(model_path("iiwa14.urdf"), "iiwa_flange");
  ASSERT_TRUE(heavy_base && plain);
  const auto total = [](const RobotModel& m) {
    double sum = 0.0;
    for (const BodyInfo& b : m.bodies()) sum += b.mass;
    return sum;
  };
  EXPECT_NEAR(total(*heavy_base), 25.61, 1e-12);
  EXPECT_NEAR(total(*plain), 25.61, 1e-12);
  EXPECT_EQ(heavy_base->bodies().front().name, "iiwa_link_1");
  expect_models_agree(*heavy_base, *plain, 5, 0.0, 0.0);
}

}  // namespace
}  // namespace impctl
