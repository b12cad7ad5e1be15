// 6-D impedance: the orientation on SO(3) (so3.hpp, task_axes.hpp), the impedance model on
// SE(3) (impedance_model.hpp), the compliance frame, the damped inverse's m and rad rows, and
// the three controllers in 6-D on a decoupled arm (three prismatic joints, then a wrist of three
// revolute joints whose axes and bodies' centres of mass meet at the end effector): its
// translation must be exactly the 3-D task's on a Cartesian arm of the same masses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "impctl/control/db_ic.hpp"
#include "impctl/control/guarded_controller.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/kdl/kdl_robot_model.hpp"
#include "impctl/robot/inverse_kinematics.hpp"
#include "impctl/robot/so3.hpp"
#include "impctl/sim/simulation.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// ---------------------------------------------------------------- SO(3)

TEST(So3, LogInvertsExpUpToPiAndNeverExceedsIt) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d a = random_unit(rng);
    // angles everywhere in [0, pi), and at the two ends where formulas break: 0 and pi
    const double theta = i < 10 ? 1e-12 * i : (i < 20 ? kPi - 1e-9 * (i - 10) : angle(rng));
    const Eigen::Vector3d phi = theta * a;
    const Eigen::Matrix3d R = so3_exp(phi);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, test::kRoundoffTol);
    const Eigen::Vector3d back = so3_log(R);
    EXPECT_LE(back.norm(), kPi + test::kRoundoffTol);
    EXPECT_NEAR((so3_exp(back) - R).norm(), 0.0, 1e-12) << "theta " << theta;
    if (theta == kPi) continue;  // a and -a: either is the logarithm
    EXPECT_NEAR((back - phi).norm(), 0.0, 1e-9) << "theta " << theta;  // acos-free: accurate near pi
    // and against Eigen's angle-axis from the matrix, another route
    const Eigen::AngleAxisd aa(R);
    EXPECT_NEAR((aa.angle() * aa.axis() - phi).norm(), 0.0, 1e-9);
  }
}

TEST(So3, ARotationBeyondPiIsTheShortWayRound) {
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  for (double theta : {kPi + 1e-6, 1.5 * kPi, 2.0 * kPi - 1e-3}) {
    const Eigen::Vector3d phi = so3_log(so3_exp(theta * a));
    EXPECT_NEAR((phi - (theta - 2.0 * kPi) * a).norm(), 0.0, 1e-9) << theta;
  }
}

TEST(So3, TheSmallAngleLimitIsTheVector) {
  // log(I + [phi]x) = phi + O(phi^3): the linear model's coordinates
  for (double s : {1e-3, 1e-5, 1e-7}) {
    const Eigen::Vector3d phi = s * Eigen::Vector3d(0.3, -0.8, 0.5);
    const Eigen::Vector3d log = so3_log(Eigen::Matrix3d::Identity() + skew(phi));
    EXPECT_LT((log - phi).norm(), s * s * s * 10.0) << s;
  }
}

TEST(So3, TheErrorIsWhatTakesBToA) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Matrix3d Ra = so3_exp(2.0 * random_unit(rng)), Rb = so3_exp(2.5 * random_unit(rng));
    const Eigen::Vector3d e = rotation_error(Ra, Rb);
    EXPECT_NEAR((so3_exp(e) * Rb - Ra).norm(), 0.0, 1e-12);
  }
}

// ---------------------------------------------------------------- the task's pose coordinates

TEST(TaskAxesPose, DifferenceAndRetractAreInverse) {
  const TaskAxes axes = TaskAxes::all();
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = so3_exp(3.0 * random_unit(rng));
    X.translation() = random_unit(rng);
    const TaskVector x = axes.coordinates(X);
    TaskVector delta(6);
    delta << 0.1 * random_unit(rng), 2.0 * random_unit(rng);
    const TaskVector y = axes.retract(x, delta);
    EXPECT_NEAR((axes.difference(y, x) - delta).norm(), 0.0, 1e-9);
    EXPECT_NEAR((axes.rotation(x) - X.linear()).norm(), 0.0, 1e-12);
  }
  // the task's rotational axes come as three or none
  EXPECT_FALSE(TaskAxes::parse("x,y,z,rx")->unsupported_reason().empty());
  EXPECT_TRUE(TaskAxes::parse("rz,ry,rx,x")->unsupported_reason().empty());
}

TEST(TaskAxesPose, ACoordinateLabelJumpingFromPiToMinusPiChangesNoError) {
  // phi = (pi - e) a and -(pi - e') a are rotations 2 e apart, not 2 pi
  const TaskAxes axes = TaskAxes::all();
  const Eigen::Vector3d a = Eigen::Vector3d(0.0, 0.6, 0.8);
  TaskVector p(6), q(6);
  p << 0, 0, 0, (kPi - 1e-3) * a;
  q << 0, 0, 0, -(kPi - 1e-3) * a;
  EXPECT_NEAR(axes.difference(p, q).norm(), 2e-3, 1e-9);
}

// ---------------------------------------------------------------- the impedance on SE(3)

ImpedanceParams six_d(double m_t, double b_t, double k_t, double m_r, double b_r, double k_r) {
  ImpedanceParams z;
  z.mass = TaskMatrix::Zero(6, 6);
  z.damping = TaskMatrix::Zero(6, 6);
  z.stiffness = TaskMatrix::Zero(6, 6);
  z.mass.diagonal() << m_t, m_t, m_t, m_r, m_r, m_r;
  z.damping.diagonal() << b_t, b_t, b_t, b_r, b_r, b_r;
  z.stiffness.diagonal() << k_t, k_t, k_t, k_r, k_r, k_r;
  return z;
}

TEST(SixDImpedance, TheSpringTorqueThroughPiIsBoundedByTheStiffnessAndContinuousElsewhere) {
  // x_0 the identity; the end effector at rest rotated by theta about a, theta from 0 to 2 pi.
  // The rotational spring's torque is K_r log(R_0 R^T): |.| <= K_r pi; between two samples that
  // do not straddle pi it changes by at most K_r times the rotation between them; at pi it
  // reverses (the short way back changes side), by no more than 2 K_r pi.
  const double k_r = 30.0;
  const ImpedanceModel model(six_d(1, 1, 1, 1, 1, k_r), 1e-3, IntegrationScheme::kExact, TaskAxes::all());
  const TaskAxes axes = TaskAxes::all();
  const TaskVector x0 = TaskVector::Zero(6), zero = TaskVector::Zero(6);
  const Eigen::Vector3d a = Eigen::Vector3d(2.0, -1.0, 0.5).normalized();
  const int steps = 6283;
  const double d_theta = 2.0 * kPi / steps;
  TaskVector previous;
  int reversals = 0;
  for (int i = 0; i <= steps; ++i) {
    const double theta = i * d_theta;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = so3_exp(theta * a);
    const TaskVector torque = model.acceleration(axes.coordinates(X), zero, x0, zero, zero).tail(3);  // M_r = 1
    EXPECT_LE(torque.norm(), k_r * kPi * (1.0 + 1e-12));
    // the restoring direction: back along -a before pi, on along +a after it
    const double along = torque.dot(a);
    EXPECT_NEAR(std::abs(along), torque.norm(), 1e-9 * k_r);
    if (theta < kPi - d_theta) {
      EXPECT_LT(along, 1e-12);
    }
    if (theta > kPi + d_theta) {
      EXPECT_GT(along, -1e-12);
    }
    if (i > 0) {
      const double jump = (torque - previous).norm();
      const bool straddles = (theta - d_theta) < kPi && theta > kPi;
      if (straddles) {
        ++reversals;
        EXPECT_LE(jump, 2.0 * k_r * kPi);
      } else {
        EXPECT_LE(jump, k_r * d_theta * (1.0 + 1e-6)) << "theta " << theta;
      }
    }
    previous = torque;
  }
  EXPECT_EQ(reversals, 1);
}

TEST(SixDImpedance, APureRotationAboutEachAxisIsTheOneDimensionalModel) {
  // about a fixed axis the rotation vector is theta a and w = thetadot a: the 6-D model on
  // SE(3) is the 1-D model in theta exactly, whatever the angle (here up to 2.5 rad)
  const double m_r = 0.2, b_r = 1.5, k_r = 40.0, dt = 1e-3;
  const ImpedanceModel six(six_d(2, 30, 500, m_r, b_r, k_r), dt, IntegrationScheme::kExact, TaskAxes::all());
  ImpedanceParams one = ImpedanceParams::identity(1);
  one.mass(0, 0) = m_r;
  one.damping(0, 0) = b_r;
  one.stiffness(0, 0) = k_r;
  const ImpedanceModel line(one, dt, IntegrationScheme::kExact);
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
    TaskVector x(6), xdot = TaskVector::Zero(6);
    x << 0.0, 0.0, 0.0, 2.5 * a;
    TaskVector theta(1), theta_dot(1);
    theta << 2.5;
    theta_dot << 0.0;
    const TaskVector x0 = TaskVector::Zero(6), zero6 = TaskVector::Zero(6), zero1 = TaskVector::Zero(1);
    for (int k = 0; k < 2000; ++k) {
      six.step(x, xdot, x0, zero6, zero6);
      line.step(theta, theta_dot, zero1, zero1, zero1);
      ASSERT_NEAR((x.tail(3) - theta(0) * a).norm(), 0.0, 1e-12) << "axis " << axis << " step " << k;
      ASSERT_NEAR((xdot.tail(3) - theta_dot(0) * a).norm(), 0.0, 1e-12);
      ASSERT_EQ(x.head(3).norm(), 0.0);
    }
    EXPECT_LT(std::abs(theta(0)), 0.1);  // it did move: the spring brought it most of the way home
  }
}

TEST(SixDImpedance, TheModelCrossesPiTheShortWay) {
  // x_0 3.1 rad about a; the model starts at -3.1 rad about a: 0.083 rad away through pi. On
  // SO(3) it goes those 0.083 rad (critically damped, never farther); coordinates treated as a
  // vector would travel 6.2 rad the long way round
  const ImpedanceModel model(six_d(1, 1, 1, 0.05, 1.0, 5.0), 1e-3, IntegrationScheme::kExact, TaskAxes::all());
  const TaskAxes axes = TaskAxes::all();
  const Eigen::Vector3d a = Eigen::Vector3d(1.0, 1.0, -1.0).normalized();
  TaskVector x(6), xdot = TaskVector::Zero(6), x0(6);
  x << 0.0, 0.0, 0.0, -3.1 * a;
  x0 << 0.0, 0.0, 0.0, 3.1 * a;
  const double start = axes.difference(x0, x).norm();
  EXPECT_NEAR(start, 2.0 * kPi - 6.2, 1e-12);
  const TaskVector zero = TaskVector::Zero(6);
  for (int k = 0; k < 1000; ++k) {
    model.step(x, xdot, x0, zero, zero);
    ASSERT_LE(axes.difference(x0, x).norm(), start * (1.0 + 1e-9)) << k;
    ASSERT_LE(x.tail(3).norm(), kPi + 1e-12);
  }
  EXPECT_LT(axes.difference(x0, x).norm(), 1e-3 * start);
}

TEST(SixDImpedance, TheSmallAngleLimitIsTheLinearModel) {
  // a rotation about a tilted axis while turning about another: the SE(3) model against the
  // linear model with the rotation vector as coordinates; they differ at second order in the
  // angle (the difference falls by ~4 when the angle halves)
  const ImpedanceParams z = six_d(2, 30, 500, 0.3, 2, 50);
  const ImpedanceModel on_se3(z, 1e-3, IntegrationScheme::kExact, TaskAxes::all());
  const ImpedanceModel linear(z, 1e-3, IntegrationScheme::kExact);
  double previous = 0.0;
  for (double s : {4e-2, 2e-2, 1e-2, 5e-3}) {
    TaskVector x(6), xdot(6), y(6), ydot(6);
    x << 0.01, -0.02, 0.03, s * Eigen::Vector3d(0.6, 0.0, 0.8);
    xdot << 0.0, 0.0, 0.0, s * Eigen::Vector3d(0.0, 10.0, 0.0);
    y = x;
    ydot = xdot;
    const TaskVector x0 = TaskVector::Zero(6), zero = TaskVector::Zero(6);
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      on_se3.step(x, xdot, x0, zero, zero);
      linear.step(y, ydot, x0, zero, zero);
      worst = std::max(worst, (x - y).norm());
    }
    EXPECT_LT(worst, s * s) << s;  // [m, rad]: a coefficient of order one per rad
    if (previous > 0.0) {
      EXPECT_NEAR(previous / worst, 4.0, 0.5) << s;
    }
    previous = worst;
  }
}

TEST(SixDImpedance, TheComplianceFrameRotatesTheStiffness) {
  // K given in C: stiff along C's x (1000), soft along its y and z (10); R_WC turns C's x onto
  // W's (1, 1, 0) / sqrt 2. A displacement along that direction meets 1000 N/m, one along W's z 10
  ImpedanceParams z = ImpedanceParams::identity(3);
  z.stiffness.diagonal() << 1000.0, 10.0, 10.0;
  z.compliance_rotation = Eigen::AngleAxisd(kPi / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const ImpedanceModel model(z, 1e-3, IntegrationScheme::kExact, TaskAxes::translation());
  const TaskVector zero = TaskVector::Zero(3);
  const TaskVector along_cx = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const TaskVector f = model.acceleration(zero, zero, along_cx, zero, zero);  // M = I: K (x_0 - x)
  EXPECT_NEAR((f - 1000.0 * along_cx).norm(), 0.0, 1e-9);
  const TaskVector f_z = model.acceleration(zero, zero, TaskVector(Eigen::Vector3d::UnitZ()), zero, zero);
  EXPECT_NEAR((f_z - 10.0 * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((model.stiffness_W() - z.compliance_rotation * z.stiffness * z.compliance_rotation.transpose()).norm(),
              0.0, 1e-9);
  // a compliance frame on a task without x, y and z is refused, the field named
  ImpedanceParams planar = ImpedanceParams::identity(2);
  planar.compliance_rotation = z.compliance_rotation;
  const ParamErrors e = planar.validate("impedance.", TaskAxes::planar_xy());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e.front().message().find("impedance.compliance_frame"), std::string::npos) << e.front().message();
}

TEST(SixDImpedance, TheComplianceFrameRotatesTheRotationalBlockAsTheTranslational) {
  // M, B, K given in C on a 6-D task: anisotropic in both blocks, K coupling C's x with the
  // rotation about C's z, and R_WC tilted about no single axis of W. In W each is T X T^T with
  // T = diag(R_WC, R_WC) (impedance_model.hpp), built here from the definition
  ImpedanceParams c = ImpedanceParams::identity(6);
  c.mass.diagonal() << 2.0, 3.0, 4.0, 0.05, 0.08, 0.1;
  c.damping.diagonal() << 40.0, 50.0, 60.0, 1.0, 2.0, 3.0;
  c.stiffness.diagonal() << 1000.0, 200.0, 50.0, 30.0, 8.0, 2.0;
  c.stiffness(0, 5) = c.stiffness(5, 0) = 5.0;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.6, 0.74).normalized()).toRotationMatrix();
  c.compliance_rotation = r;
  const TaskAxes axes = TaskAxes::all();
  ASSERT_TRUE(c.validate("impedance.", axes).empty());
  const ImpedanceModel model(c, 1e-3, IntegrationScheme::kExact, axes);
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Zero();
  t.topLeftCorner<3, 3>() = r;
  t.bottomRightCorner<3, 3>() = r;
  const auto in_world = [&](const TaskMatrix& x) { return Eigen::Matrix<double, 6, 6>(t * x * t.transpose()); };
  EXPECT_LT((model.mass_W() - in_world(c.mass)).norm(), 1e-12 * c.mass.norm());
  EXPECT_LT((model.damping_W() - in_world(c.damping)).norm(), 1e-12 * c.damping.norm());
  EXPECT_LT((model.stiffness_W() - in_world(c.stiffness)).norm(), 1e-12 * c.stiffness.norm());
  // the rotational block alone, and the coupling block: R K_r R^T, R K_tr R^T
  EXPECT_LT((model.stiffness_W().bottomRightCorner(3, 3) - r * c.stiffness.bottomRightCorner(3, 3) * r.transpose()).norm(),
            1e-12 * 30.0);
  EXPECT_LT((model.stiffness_W().topRightCorner(3, 3) - r * c.stiffness.topRightCorner(3, 3) * r.transpose()).norm(),
            1e-12 * 30.0);
  // at rest at the identity, x_0 turned by theta about W's u: the acceleration is the one of C's
  // impedance for the same turn seen in C (R^T u), mapped back: T M^-1 K [0; theta R^T u]
  const Eigen::Vector3d u = Eigen::Vector3d(-0.2, 0.9, 0.4).normalized();
  const double theta = 0.01;
  TaskVector x0 = TaskVector::Zero(6);
  x0.tail(3) = theta * u;
  const TaskVector zero = TaskVector::Zero(6);
  const TaskVector a = model.acceleration(zero, zero, x0, zero, zero);
  Eigen::Matrix<double, 6, 1> turn_c = Eigen::Matrix<double, 6, 1>::Zero();
  turn_c.tail<3>() = theta * r.transpose() * u;
  const Eigen::Matrix<double, 6, 1> expected = t * (c.mass.llt().solve(Eigen::MatrixXd(c.stiffness)) * turn_c);
  EXPECT_LT((a - expected).norm(), 1e-9 * expected.norm()) << a.transpose() << "\n" << expected.transpose();
  // the coupling makes a turn push the translation too, along R's image of C's x
  EXPECT_GT(std::abs(a.head(3).dot(r.col(0))), 1e-3 * a.norm());
}

// ---------------------------------------------------------------- the damped inverse, m and rad

TEST(SixDDampedInverse, RotationalRowsHaveTheirOwnRegion) {
  // J = diag(0.5 m, 0.5 m, 0.5 m, 1, 1, s): the translational rows far from their region; the
  // last rotational row's singular value s goes from outside its region (0.05 rad) to inside
  JacobianDamping rule;
  const TaskAxes axes = TaskAxes::all();
  for (double s : {0.2, 0.06, 0.04, 0.01, 0.0}) {
    TaskJacobian j = TaskJacobian::Zero(6, 6);
    j.diagonal() << 0.5, 0.5, 0.5, 1.0, 1.0, s;
    const DampedInverse inv(j, rule, axes);
    TaskVector v(6);
    v << 1, 2, 3, 4, 5, 6;
    const JointVector qdot = inv.solve(v);
    const double ratio = s / rule.singular_region_rotation;
    const double lambda2 = ratio >= 1.0 ? 0.0 : (1.0 - ratio * ratio) * std::pow(rule.max_damping_rotation, 2);
    // the closed form, row by row: j_i v_i / (j_i^2 + lambda_i^2) with lambda_t^2 scaled alike
    const double lambda2_t = ratio >= 1.0 ? 0.0 : (1.0 - ratio * ratio) * std::pow(rule.max_damping, 2);
    for (int i = 0; i < 6; ++i) {
      const double l2 = i < 3 ? lambda2_t : lambda2;
      const double want = j(i, i) * v(i) / (j(i, i) * j(i, i) + l2);
      EXPECT_NEAR(qdot(i), std::isfinite(want) ? want : 0.0, 1e-9) << "s " << s << " row " << i;
    }
    EXPECT_EQ(inv.conditioning().status == JacobianStatus::kNearSingular, s < rule.singular_region_rotation) << s;
  }
  // a translational task's rule is the one-unit rule, bit for bit
  TaskJacobian j3 = TaskJacobian::Zero(3, 3);
  j3.diagonal() << 0.5, 0.01, 0.3;
  const TaskVector v3 = Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(DampedInverse(j3, rule, TaskAxes::translation()).solve(v3), DampedInverse(j3, rule).solve(v3));
}

// ---------------------------------------------------------------- the decoupled arm

std::string inertial(double mass, double ixx, double iyy, double izz) {
  std::ostringstream s;
  s << "<inertial><origin xyz='0 0 0'/><mass value='" << mass << "'/><inertia ixx='" << ixx << "' ixy='0' ixz='0' iyy='"
    << iyy << "' iyz='0' izz='" << izz << "'/></inertial>";
  return s.str();
}

// Three prismatic joints along x, y, z (masses 3, 2 and 1.5 kg), then, when `wrist`, three
// revolute joints about z, y, x meeting at the end effector with bodies of 0.3, 0.2, 0.1 kg
// centred there; without the wrist the last slider carries the wrist's 0.6 kg itself.
std::string cartesian_arm(bool wrist) {
  std::ostringstream u;
  u << "<robot name='cartesian'><link name='base'/>";
  const char* sliders[3][2] = {{"sx", "1 0 0"}, {"sy", "0 1 0"}, {"sz", "0 0 1"}};
  const double slider_mass[3] = {3.0, 2.0, wrist ? 1.5 : 2.1};
  std::string parent = "base";
  for (int i = 0; i < 3; ++i) {
    u << "<link name='" << sliders[i][0] << "'>" << inertial(slider_mass[i], 0.01, 0.01, 0.01) << "</link>";
    u << "<joint name='j_" << sliders[i][0] << "' type='prismatic'><parent link='" << parent << "'/><child link='"
      << sliders[i][0] << "'/><origin xyz='" << (i == 0 ? "0.3 0 0.2" : "0 0 0") << "'/><axis xyz='" << sliders[i][1]
      << "'/><limit lower='-2' upper='2' effort='1000' velocity='2'/></joint>";
    parent = sliders[i][0];
  }
  if (wrist) {
    const char* axes[3][2] = {{"wz", "0 0 1"}, {"wy", "0 1 0"}, {"wx", "1 0 0"}};
    const double mass[3] = {0.3, 0.2, 0.1};
    for (int i = 0; i < 3; ++i) {
      u << "<link name='" << axes[i][0] << "'>" << inertial(mass[i], 0.004 + 0.001 * i, 0.003, 0.002 + 0.001 * i)
        << "</link>";
      u << "<joint name='j_" << axes[i][0] << "' type='revolute'><parent link='" << parent << "'/><child link='"
        << axes[i][0] << "'/><origin xyz='0 0 0'/><axis xyz='" << axes[i][1]
        << "'/><limit lower='-6.3' upper='6.3' effort='100' velocity='3'/></joint>";
      parent = axes[i][0];
    }
  }
  u << "</robot>";
  return u.str();
}

std::shared_ptr<const RobotModel> load_arm(bool wrist) {
  kdl::KdlLoadOptions o;
  o.tip_link = wrist ? "wx" : "sz";
  auto r = kdl::load_urdf_string(cartesian_arm(wrist), o);
  if (!r.ok()) ADD_FAILURE() << r.errors.front().message();
  return std::shared_ptr<const RobotModel>(std::move(r.model));
}

TEST(DecoupledArm, ItsTranslationAndRotationAreDecoupled) {
  // the premise of the comparison below: J and H block-diagonal, h's wrist part gravity-free
  const auto arm = load_arm(true);
  ASSERT_TRUE(arm);
  RobotData d = arm->make_data();
  JointVector q(6), qdot(6);
  q << 0.1, -0.2, 0.05, 0.7, -0.4, 1.1;
  qdot << 0.3, -0.1, 0.2, 1.0, -2.0, 0.5;
  arm->compute(q, qdot, d);
  EXPECT_NEAR(d.J_WE.block(0, 3, 3, 3).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.J_WE.block(3, 0, 3, 3).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.H.block(0, 3, 3, 3).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.h(0), 0.0, 1e-12);  // no gravity along x, y
  EXPECT_NEAR(d.h(1), 0.0, 1e-12);
  EXPECT_NEAR(d.h(2), (1.5 + 0.6) * 9.81, 1e-9);  // m g of what the z slider carries
}

struct Press6D {
  double control_period = 1e-3;  // [s]
  // press the wall x = 0.35 (x_0 1 cm beyond it) while sliding along y, and, in 6-D, turn the
  // end effector from its start orientation to one 2.8 rad away (a rotation error near pi)
  SimulationResult run(const RobotModel& arm, bool six_d, Method method) const {
    const TaskAxes axes = six_d ? TaskAxes::all() : TaskAxes::translation();
    const int n = arm.joint_count();
    JointVector q_start = JointVector::Zero(n);
    RobotData d = arm.make_data();
    arm.compute_kinematics(q_start, d);
    TaskVector x0 = axes.coordinates(d.X_WE);
    x0(0) = 0.36;
    x0(1) = 0.05;
    if (six_d) x0.tail(3) = 2.8 * Eigen::Vector3d(0.0, 0.6, 0.8);
    const ConstantTrajectory trajectory(x0);
    ImpedanceParams z;
    if (six_d) {
      z = six_d_params();
    } else {
      z.mass = 2.0 * TaskMatrix::Identity(3, 3);
      z.damping = 60.0 * TaskMatrix::Identity(3, 3);
      z.stiffness = 800.0 * TaskMatrix::Identity(3, 3);
    }
    WallParams w;
    w.point = Eigen::Vector3d(0.35, 0.0, 0.0);
    w.normal = Eigen::Vector3d::UnitX();
    w.stiffness = 2e4;
    const Wall wall(w);
    SimulationSettings s;
    s.duration = 1.0;
    s.control_period = control_period;
    const ImpedanceModel model(z, s.control_period, IntegrationScheme::kExact, axes);
    InnerLoopParams gains;
    gains.p_gain = 2500.0 * JointMatrix::Identity(n, n);
    gains.d_gain = 100.0 * JointMatrix::Identity(n, n);
    const PdInverseDynamicsLoop loop(gains);
    const Simulation sim(arm, axes, wall, z, trajectory, ForceSensorParams{}, s);
    switch (method) {
      case Method::kDynamicsBased: return sim.run(DynamicsBasedController(arm, axes, model, trajectory), q_start);
      case Method::kPositionBased:
        return sim.run(PositionBasedController(arm, axes, model, trajectory, loop), q_start);
      case Method::kInstantaneousModel: break;
    }
    return sim.run(InstantaneousModelController(arm, axes, model, trajectory, loop), q_start);
  }
  static ImpedanceParams six_d_params() {
    ImpedanceParams z = six_d(2.0, 60.0, 800.0, 0.05, 1.0, 5.0);
    return z;
  }
};

TEST(DecoupledArm, TheTranslationOfA6DRunIsThe3DRun) {
  const auto wrist = load_arm(true), cartesian = load_arm(false);
  ASSERT_TRUE(wrist && cartesian);
  const Press6D press;
  for (Method m : {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel}) {
    const SimulationResult six = press.run(*wrist, true, m), three = press.run(*cartesian, false, m);
    ASSERT_FALSE(six.metrics.diverged) << method_name(m) << " " << six.metrics.status;
    ASSERT_EQ(six.samples.size(), three.samples.size());
    double worst = 0.0, worst_force = 0.0;
    for (std::size_t k = 0; k < six.samples.size(); ++k) {
      worst = std::max(worst, (six.samples[k].x.head(3) - three.samples[k].x).norm());
      worst_force = std::max(worst_force, (six.samples[k].force.head(3) - three.samples[k].force).norm());
    }
    EXPECT_LT(worst, 1e-9) << method_name(m);  // [m]
    EXPECT_LT(worst_force, 1e-5) << method_name(m);  // [N], through a 2e4 N/m wall
    // it did press: at rest the two springs in series, K_m K_e / (K_m + K_e) times x_0's 1 cm
    const double series = 800.0 * 2e4 / (800.0 + 2e4) * 0.01;
    EXPECT_NEAR(six.samples.back().force(0), series, 0.02 * series) << method_name(m);
    // and the orientation: from 2.8 rad away to x_0's, following the ideal impedance's on SO(3)
    const SimulationSample& last = six.samples.back();
    const TaskAxes axes = TaskAxes::all();
    const double to_x0 = axes.difference(last.x, last.x0).tail(3).norm();
    EXPECT_LT(to_x0, 0.01) << method_name(m);  // critically damped at 10 rad/s: ~1e-3 rad after 1 s
    std::printf("[ measured ] %s: translation 6-D vs 3-D %.2e m; orientation vs the reference: peak %.2e rad\n",
                std::string(method_name(m)).c_str(), worst, six.metrics.peak_orientation_error);
    // DB-IC with the exact model is the impedance but for the torque's zero-order hold: its
    // orientation error is the sampling's, first order in the period (halves with it)
    if (m == Method::kDynamicsBased) {
      Press6D faster = press;
      faster.control_period = 5e-4;
      const double ratio = six.metrics.peak_orientation_error / faster.run(*wrist, true, m).metrics.peak_orientation_error;
      EXPECT_NEAR(ratio, 2.0, 0.3);
    }
    EXPECT_EQ(three.metrics.peak_orientation_error, 0.0);
  }
}

TEST(DecoupledArm, TheInverseKinematicsTakesTheShortWayThroughPi) {
  // the wrist at 3.1 rad about z, the target -3.1 rad about z (0.083 rad away through pi): the
  // IK moves the wrist's z joint by 0.083 rad, not by 6.2
  const auto arm = load_arm(true);
  const TaskAxes axes = TaskAxes::all();
  JointVector seed = JointVector::Zero(6);
  seed(3) = 3.1;
  RobotData d = arm->make_data();
  arm->compute_kinematics(seed, d);
  TaskVector target = axes.coordinates(d.X_WE);
  target.tail(3) = Eigen::Vector3d(0.0, 0.0, -3.1);
  const IkResult ik = inverse_kinematics_dls(*arm, axes, target, seed, DlsSettings{}, d);
  EXPECT_EQ(ik.status, IkStatus::kOk);
  EXPECT_NEAR(ik.q(3) - seed(3), 2.0 * kPi - 6.2, 1e-9);
  EXPECT_LT(ik.iterations, 10);
}

TEST(DecoupledArm, TheGuardLimitsForceInNAndMomentInNm) {
  // 5000 N and 500 N m pass (ranges 1e4 N, 1e3 N m); 2000 N m faults as a moment, and 2e4 N as a
  // force, though |F_int| as one vector would pass, or fault, the other way
  const auto arm = load_arm(true);
  const TaskAxes axes = TaskAxes::all();
  const ImpedanceParams z = Press6D::six_d_params();
  const ImpedanceModel model(z, 1e-3, IntegrationScheme::kExact, axes);
  JointVector q = JointVector::Zero(6);
  RobotData d = arm->make_data();
  arm->compute_kinematics(q, d);
  const ConstantTrajectory x0(axes.coordinates(d.X_WE));
  const DynamicsBasedController db(*arm, axes, model, x0);
  GuardParams limits = GuardParams::for_model(*arm);
  const GuardedController guard(db, limits);
  const auto fault_for = [&](double force, double moment) {
    ControllerData data = guard.make_data();
    ControllerInput in = guard.make_input();
    ControllerOutput out = guard.make_output();
    in.q = q;
    guard.reset(in, data);
    in.F_int_W << force, 0.0, 0.0, 0.0, moment, 0.0;
    guard.update(in, data, out);
    return out.guard.fault;
  };
  EXPECT_EQ(fault_for(5000.0, 500.0), Fault::kNone);
  EXPECT_EQ(fault_for(100.0, 2000.0), Fault::kMomentOutOfRange);
  EXPECT_EQ(fault_for(2e4, 10.0), Fault::kForceOutOfRange);
  EXPECT_EQ(fault_for(9990.0, 900.0), Fault::kNone);  // |[f; n]| = 10030 would fault
}

TEST(DecoupledArm, AControllerRefusesAnImpedanceWithoutTheTasksGeometry) {
  const auto arm = load_arm(true);
  const TaskAxes axes = TaskAxes::all();
  const ImpedanceParams z = Press6D::six_d_params();
  const ImpedanceModel euclidean(z, 1e-3, IntegrationScheme::kExact);
  const ConstantTrajectory x0(TaskVector::Zero(6));
  try {
    const DynamicsBasedController c(*arm, axes, euclidean, x0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has orientation"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace impctl
