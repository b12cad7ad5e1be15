// The force sensor model (noise, low-pass, delay), the computation delay of the simulation, and
// the wall along any normal, each against a closed form or a count worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "impctl/robot/linear_axis.hpp"
#include "impctl/sim/force_profile.hpp"
#include "impctl/sim/force_sensor.hpp"
#include "impctl/sim/ideal_impedance.hpp"
#include "impctl/sim/simulation.hpp"
#include "impctl/sim/wall.hpp"
#include "test_support.hpp"

namespace impctl {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

TEST(ForceSensor, IdealByDefault) {
  ForceSensor s(ForceSensorParams{}, 1e-3);
  for (int k = 0; k < 10; ++k) {
    const Vec2 f(3.0 * k, -1.0 / (k + 1));
    EXPECT_EQ(s.measure(f), f);
  }
}

TEST(ForceSensor, NoiseHasTheConfiguredStandardDeviationAndNoBias) {
  ForceSensorParams p;
  p.noise_std = 2.0;
  p.seed = 7;
  ForceSensor s(p, 1e-3);
  constexpr int kN = 100000;
  double sum[2] = {0, 0}, sum_sq[2] = {0, 0}, cross = 0.0;
  const Vec2 f(10.0, -5.0);
  for (int k = 0; k < kN; ++k) {
    const Vec2 e = s.measure(f) - f;
    for (int i = 0; i < 2; ++i) {
      sum[i] += e(i);
      sum_sq[i] += e(i) * e(i);
    }
    cross += e(0) * e(1);
  }
  for (int i = 0; i < 2; ++i) {
    const double mean = sum[i] / kN;
    const double sd = std::sqrt(sum_sq[i] / kN - mean * mean);
    // standard errors: of the mean sigma / sqrt(N) = 0.0063 N, of the sd sigma / sqrt(2N) = 0.0045 N; 5 of each
    EXPECT_LT(std::abs(mean), 5 * 2.0 / std::sqrt(kN)) << "axis " << i;
    EXPECT_NEAR(sd, 2.0, 5 * 2.0 / std::sqrt(2.0 * kN)) << "axis " << i;
  }
  EXPECT_LT(std::abs(cross / kN), 5 * 4.0 / std::sqrt(kN));  // the axes are independent
  // seeded: the same seed, the same sequence
  ForceSensor a(p, 1e-3), b(p, 1e-3);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(a.measure(f), b.measure(f));
}

TEST(ForceSensor, TheLowPassHasItsGainAtTheCutoff) {
  // a sine at the cutoff frequency: the first-order filter y += alpha (u - y), alpha = 1 -
  // exp(-2 pi f_c dt), has the gain |alpha / (1 - (1 - alpha) e^{-j w dt})|, which tends to
  // 1/sqrt(2) as dt -> 0
  ForceSensorParams p;
  p.cutoff_hz = 10.0;
  const double dt = 1e-4;
  ForceSensor s(p, dt);
  const double w = 2.0 * std::numbers::pi * p.cutoff_hz;
  const double alpha = 1.0 - std::exp(-w * dt);
  const double gain = std::abs(alpha / (1.0 - (1.0 - alpha) * std::exp(std::complex<double>(0.0, -w * dt))));
  double amplitude = 0.0;
  const int settle = static_cast<int>(1.0 / dt);  // 10 time constants
  const int period = static_cast<int>(std::lround(1.0 / (p.cutoff_hz * dt)));
  for (int k = 0; k < settle + 2 * period; ++k) {
    const double y = s.measure(Vec1(std::sin(w * k * dt)))(0);
    if (k >= settle) amplitude = std::max(amplitude, std::abs(y));
  }
  EXPECT_NEAR(amplitude, gain, 2e-4);  // the sampled peak of a 1000-sample period: within cos(pi / 1000) = 1 - 5e-6, plus the decayed transient
  EXPECT_NEAR(gain, 1.0 / std::sqrt(2.0), 1e-3);  // the continuous filter's -3 dB
  // and a constant passes unchanged (unit DC gain)
  ForceSensor dc(p, dt);
  double y = 0.0;
  for (int k = 0; k < 20000; ++k) y = dc.measure(Vec1(5.0))(0);
  EXPECT_DOUBLE_EQ(y, 5.0);
}

TEST(ForceSensor, DelayIsExactToTheSample) {
  for (int d : {0, 1, 3, 17}) {
    ForceSensorParams p;
    p.delay_samples = d;
    ForceSensor s(p, 1e-3);
    for (int k = 0; k < 60; ++k) {
      const double m = s.measure(Vec1(k == 20 ? 1.0 : 0.0))(0);
      EXPECT_EQ(m, k == 20 + d ? 1.0 : 0.0) << "delay " << d << " sample " << k;
    }
  }
}

// a controller whose torque is its own sample count: what the plant is given shows the delay
// (its count is its run's state: its own part of the data, as a user's own method keeps its own)
class CountingController final : public ImpedanceController {
 public:
  Method method() const noexcept override { return Method::kDynamicsBased; }
  const RobotModel& model() const noexcept override { return axis_; }
  const TaskAxes& task_axes() const noexcept override { return x_; }

 private:
  struct Count final : ControllerState {
    long n = 0;
  };
  std::unique_ptr<ControllerState> make_state() const override { return std::make_unique<Count>(); }
  void do_reset(const ControllerInput&, ControllerData& d) const noexcept override { d.own<Count>().n = 0; }
  void do_update(const ControllerInput&, ControllerData& d, ControllerOutput& out) const noexcept override {
    out.tau(0) = static_cast<double>(++d.own<Count>().n);
  }

 private:
  LinearAxis axis_{LinearAxisParams{1.0, 0.0, 0.0}};
  TaskAxes x_ = TaskAxes::parse("x").value();
};

SimulationResult run_axis(int computation_delay, int sensor_delay, const ImpedanceController& c) {
  const LinearAxis plant({1.0, 0.0, 0.0});
  WallParams far;
  far.point = Eigen::Vector3d(1e3, 0.0, 0.0);
  const Wall wall(far);
  const ImpedanceParams imp = ImpedanceParams::identity(1);
  const ConstantTrajectory traj(TaskVector::Zero(1));
  SimulationSettings s;
  s.duration = 0.05;
  s.control_period = 1e-3;
  s.plant_step = 1e-3;
  s.computation_delay = computation_delay;
  ForceSensorParams sensor;
  sensor.delay_samples = sensor_delay;
  Simulation sim(plant, TaskAxes::parse("x").value(), wall, imp, traj, sensor, s);
  // a force that changes every sample, F = 1000 t: the delayed reading shows which sample it is
  struct Ramp final : ForceProfile {
    Vector at(double t) const noexcept override { return Vector::Constant(1, 1000.0 * t); }
  };
  static const Ramp ramp;
  sim.set_force_profile(&ramp);
  return sim.run(c, JointVector::Zero(1));
}

TEST(SimulationDelays, ComputationDelayIsExactToTheSample) {
  for (int d : {0, 1, 4}) {
    CountingController c;
    const auto r = run_axis(d, 0, c);
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      // the torque computed at sample k (value k + 1) is applied from sample k + d; before
      // that the queue holds the start's bias torque, 0 for this plant at rest
      const double expected = k >= static_cast<std::size_t>(d) ? static_cast<double>(k - d + 1) : 0.0;
      EXPECT_EQ(r.samples[k].tau(0), expected) << "delay " << d << " sample " << k;
    }
  }
}

TEST(SimulationDelays, SensorDelayIsExactToTheSample) {
  for (int d : {0, 2, 5}) {
    CountingController c;
    const auto r = run_axis(0, d, c);
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      // the ramp's value at sample k is k (1000 t at t = k ms); the reading is that of
      // sample k - d, and before the first d samples the first reading
      const double expected = static_cast<double>(k >= static_cast<std::size_t>(d) ? k - d : 0);
      EXPECT_NEAR(r.samples[k].force(0), static_cast<double>(k), test::kNumericAbsTol);
      EXPECT_NEAR(r.samples[k].force_measured(0), expected, test::kNumericAbsTol) << "delay " << d << " sample " << k;
    }
  }
}

TEST(Wall, AnyNormalPushesAlongItWithTheSpringsForce) {
  std::mt19937_64 rng(test::kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    WallParams p;
    p.normal = Vec3(u(rng), u(rng), u(rng)).normalized();  // any direction in W
    p.point = Vec3(u(rng), u(rng), u(rng));
    p.stiffness = 1e5 * (1.5 + u(rng));
    const Wall wall(p);
    // a direction in the plane, at a random angle about the normal
    const Vec3 t1 = p.normal.unitOrthogonal(), t2 = p.normal.cross(t1);
    const double turn = std::numbers::pi * u(rng);
    const Vec3 tangent = std::cos(turn) * t1 + std::sin(turn) * t2;
    const double depth = 0.01 * u(rng);  // inside for depth > 0
    const Vec3 x = p.point + depth * p.normal + 0.3 * u(rng) * tangent;
    const Vec3 f = wall.force(x, 0.2 * u(rng) * tangent);  // sliding along the surface
    EXPECT_NEAR(wall.penetration(x), depth, test::kRoundoffTol);
    EXPECT_EQ(wall.in_contact(x), depth > 0.0);
    const Vec3 expected = depth > 0.0 ? Vec3(p.stiffness * depth * p.normal) : Vec3::Zero();
    EXPECT_LT((f - expected).norm(), test::kNumericAbsTol * (1.0 + expected.norm())) << "normal " << p.normal.transpose();
    EXPECT_NEAR(f.dot(tangent), 0.0, test::kNumericAbsTol);  // frictionless
  }
}

TEST(Wall, DampingAddsOnApproachAndNeverPulls) {
  std::mt19937_64 rng(test::kSeed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    WallParams p;
    p.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    p.stiffness = 1e5;
    p.damping = 500.0;
    const Wall wall(p);
    const double depth = 0.001 * (1.0 + u(rng));  // inside
    const double approach = 2.0 * u(rng);         // > 0: moving into the wall
    const Vec3 x = depth * p.normal;
    const Vec3 f = wall.force(x, approach * p.normal);
    const double magnitude = p.stiffness * depth + p.damping * approach;
    // along the normal, never pulling: max(0, K d + B ddot)
    EXPECT_GE(f.dot(p.normal), 0.0);
    EXPECT_NEAR(f.dot(p.normal), std::max(0.0, magnitude), test::kNumericAbsTol * std::abs(magnitude) + test::kRoundoffTol);
    if (approach > 0.0) {
      EXPECT_GT(f.norm(), p.stiffness * depth);  // damping adds when approaching
    }
  }
}

// The ideal impedance at rest: off the wall, the impedance's spring balances the external force,
// x = x_0 - K^-1 F_ext, and its F_int is F_ext; pressed into the wall, the impedance and the wall are
// two springs in series, K (x_0 - x) = K_e (x - x_wall) along the normal.
TEST(IdealImpedance, SettlesWhereItsSpringBalancesTheExternalForceAndTheWall) {
  const TaskAxes axes = TaskAxes::planar_xy();
  ImpedanceParams imp = ImpedanceParams::identity(2);
  imp.damping = 35.0 * TaskMatrix::Identity(2, 2);
  imp.stiffness = 625.0 * TaskMatrix::Identity(2, 2);
  WallParams wp;
  wp.point = Vec3(0.5, 0.0, 0.0);
  wp.stiffness = 1e4;
  const Wall wall(wp);
  const double h = 1e-4;
  const Eigen::Isometry3d start(Eigen::Translation3d(0.4, 0.1, 0.2));
  TaskVector f_ext(2);
  f_ext << 5.0, -3.0;
  const StepForce profile(f_ext, 0.0);
  for (const double x_0 : {0.4, 0.51}) {
    TaskVector x0(2);
    x0 << x_0, 0.1;
    const ConstantTrajectory trajectory(x0);
    IdealImpedance reference(axes, wall, imp, trajectory, h);
    reference.set_force_profile(&profile);
    IdealImpedanceState s = reference.start(start);
    EXPECT_EQ(s.p_rest_WE, start.translation());
    for (int k = 0; k < 30000; ++k) reference.step(s, k * h);  // 3 s: e^{-17.5 * 3} of the start is left
    const double x_wall = (625.0 * x_0 - 5.0 + 1e4 * 0.5) / (625.0 + 1e4);
    const bool pressed = x_0 > 0.5;
    EXPECT_EQ(reference.in_contact(s), pressed);
    EXPECT_EQ(reference.x0_inside(3.0, s.p_rest_WE), pressed);
    EXPECT_NEAR(s.x(0), pressed ? x_wall : x_0 - 5.0 / 625.0, 1e-12);
    EXPECT_NEAR(s.x(1), 0.1 + 3.0 / 625.0, 1e-12);
    EXPECT_NEAR(s.xdot.norm(), 0.0, 1e-10);
    const TaskVector f = reference.force(s, 3.0);
    EXPECT_NEAR(f(0), 5.0 + (pressed ? 1e4 * (x_wall - 0.5) : 0.0), 1e-8);
    EXPECT_NEAR(f(1), -3.0, 1e-12);
  }
}

}  // namespace
}  // namespace impctl
