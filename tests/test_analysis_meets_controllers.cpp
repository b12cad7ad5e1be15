// The 1-D analysis meets the real controllers. The analysis composes its own copy of the three
// laws (closed_loop.cpp); here the library's DynamicsBasedController, PositionBasedController
// and InstantaneousModelController drive the 1-D plant of Eq. 6 (LinearAxis, a prismatic joint),
// holding a LinearAxis of the estimated parameters (Eq. 28), in the sampled closed-loop
// simulation. Their responses to a force step, an x_0 step and an x_0 ramp must converge to the
// composed loop's exact responses (matrix exponential of A and B) as the control period dt
// shrinks.
//
// The rate expected is first order in dt: the controller samples the state and holds its
// torque over the period (zero-order hold), which is the continuous law delayed by dt/2 on
// average, an O(dt) perturbation of a stable loop; the plant's RK4 (step dt/2) and PB-IC's
// exact model step add only O(dt^4) and nothing. Halving dt must halve the error, and the
// Richardson extrapolation 2 x(dt/2) - x(dt) must land on the composed loop's response.
//
// This is also the outside check of the B matrices: the force step exercises B's F_int column,
// the step its x_0 column, the ramp its xdot_0 column.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "impctl/analysis1d/accuracy.hpp"
#include "impctl/analysis1d/closed_loop.hpp"
#include "impctl/analysis1d/eigen_analysis.hpp"
#include "impctl/analysis1d/sampled_loop.hpp"
#include "impctl/control/db_ic.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"
#include "impctl/robot/linear_axis.hpp"
#include "impctl/sim/force_profile.hpp"
#include "impctl/sim/simulation.hpp"
#include "build_kind.hpp"
#include "test_support.hpp"
#include "tolerances.hpp"

namespace impctl {
namespace {

using analysis1d::Params;
using Vec1 = Eigen::Matrix<double, 1, 1>;

constexpr Method kMethods[] = {Method::kDynamicsBased, Method::kPositionBased, Method::kInstantaneousModel};
constexpr double kHorizon = 0.5;     // [s]
constexpr double kGridStep = 0.005;  // the responses are compared every 5 ms
constexpr double kForce = 10.0;      // [N]
constexpr double kX0 = 0.01;         // [m]
constexpr double kRamp = 0.05;       // [m/s]

enum class Input { kForceStep, kX0Step, kX0Ramp };
const char* input_name(Input i) {
  switch (i) {
    case Input::kForceStep: return "force step";
    case Input::kX0Step: return "x_0 step";
    case Input::kX0Ramp: return "x_0 ramp";
  }
  return "?";
}

/// x_0(t) = v t, xdot_0 = v
class RampTrajectory final : public VirtualTrajectory {
 public:
  explicit RampTrajectory(double speed) : v_(speed) {}
  int size() const noexcept override { return 1; }
  void sample(double t, Vector& x0, Vector& xdot0) const noexcept override {
    x0 = Vector::Constant(1, v_ * t);
    xdot0 = Vector::Constant(1, v_);
  }

 private:
  double v_;
};

LinearAxisParams axis(const analysis1d::MassSpringDamper& m) { return {m.mass, m.damping, m.stiffness}; }

/// The composed loop under `input`, as one autonomous linear system Z' = S Z with
/// Z = [X; x_0; 1] and X(0) = 0:  S = [A, B_x0, B_xd0 v + B_F F; 0, 0, v; 0, 0, 0].
struct Augmented {
  Eigen::Matrix<double, 6, 6> s = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> start = Eigen::Matrix<double, 6, 1>::Zero();
  /// row `index` of X at time t, exactly (matrix exponential)
  double at(double t, int index) const { return ((s * t).exp() * start)(index); }
};

Augmented augmented(const Params& p, Method m, Input input) {
  const analysis1d::ClosedLoop loop = analysis1d::compose_closed_loop(p, m);
  Augmented z;
  z.s.topLeftCorner<4, 4>() = loop.a;
  z.start(5) = 1.0;
  switch (input) {
    case Input::kForceStep: z.s.block<4, 1>(0, 5) = loop.b.col(2) * kForce; break;
    case Input::kX0Step:
      z.start(4) = kX0;
      z.s.block<4, 1>(0, 4) = loop.b.col(0);
      break;
    case Input::kX0Ramp:
      z.s.block<4, 1>(0, 4) = loop.b.col(0);
      z.s.block<4, 1>(0, 5) = loop.b.col(1) * kRamp;
      z.s(4, 5) = kRamp;
      break;
  }
  return z;
}

int grid_points() { return static_cast<int>(std::lround(kHorizon / kGridStep)) + 1; }

/// x_p of the composed loop on the grid, exactly
std::vector<double> exact_plant_response(const Params& p, Method m, Input input) {
  const Augmented z = augmented(p, m, input);
  std::vector<double> x;
  for (int j = 0; j < grid_points(); ++j) x.push_back(z.at(j * kGridStep, analysis1d::kXp));
  return x;
}

struct Response {
  std::vector<double> x_p;      // on the grid
  std::vector<double> x_ideal;  // the simulation's ideal impedance, on the grid
  bool diverged = false;
};

/// The real controller of `m` on the true LinearAxis, sampled every dt, its torque applied
/// `delay` samples late, the plant stepped by RK4 at `plant_step`.
SimulationResult run_sampled(const Params& p, Method m, Input input, double dt, int delay, double plant_step,
                             double duration) {
  const LinearAxis plant(axis(p.plant));
  const LinearAxis belief(axis(analysis1d::estimated_plant(p.plant, p.errors)));
  const TaskAxes x_axis = TaskAxes::parse("x").value();
  ImpedanceParams imp;
  imp.mass = TaskMatrix::Constant(1, 1, p.impedance.mass);
  imp.damping = TaskMatrix::Constant(1, 1, p.impedance.damping);
  imp.stiffness = TaskMatrix::Constant(1, 1, p.impedance.stiffness);
  const ImpedanceModel pb_model(imp, dt, IntegrationScheme::kExact);
  const ImpedanceModel im_model(imp, p.im_step, p.im_predictor);
  InnerLoopParams pb_gains, im_gains;
  pb_gains.p_gain = JointMatrix::Constant(1, 1, p.pb.p_gain);
  pb_gains.d_gain = JointMatrix::Constant(1, 1, p.pb.d_gain);
  im_gains.p_gain = JointMatrix::Constant(1, 1, p.im.p_gain);
  im_gains.d_gain = JointMatrix::Constant(1, 1, p.im.d_gain);
  const PdInverseDynamicsLoop pb_loop(pb_gains), im_loop(im_gains);

  const ConstantTrajectory constant(TaskVector::Constant(1, input == Input::kX0Step ? kX0 : 0.0));
  const RampTrajectory ramp(kRamp);
  const VirtualTrajectory& trajectory = input == Input::kX0Ramp ? static_cast<const VirtualTrajectory&>(ramp) : constant;
  const StepForce force(TaskVector::Constant(1, input == Input::kForceStep ? kForce : 0.0), 0.0);

  const DynamicsBasedController db(belief, x_axis, pb_model, trajectory);
  const PositionBasedController pb(belief, x_axis, pb_model, trajectory, pb_loop);
  const InstantaneousModelController im(belief, x_axis, im_model, trajectory, im_loop);
  const ImpedanceController& controller = m == Method::kDynamicsBased   ? static_cast<const ImpedanceController&>(db)
                                          : m == Method::kPositionBased ? static_cast<const ImpedanceController&>(pb)
                                                                        : im;
  WallParams far_wall;  // never reached: F_int is the step alone, as in the analysis
  far_wall.point = Eigen::Vector3d(1e3, 0.0, 0.0);
  const Wall wall(far_wall);
  SimulationSettings s;
  s.duration = duration;
  s.control_period = dt;
  s.plant_step = plant_step;
  s.computation_delay = delay;
  s.divergence_speed = 1e6;
  Simulation sim(plant, x_axis, wall, imp, trajectory, ForceSensorParams{}, s);
  sim.set_force_profile(&force);
  return sim.run(controller, JointVector::Zero(1));
}

/// The same at delay 0 and a plant step of dt / 2, on the 5 ms grid.
Response simulate(const Params& p, Method m, Input input, double dt) {
  const SimulationResult r = run_sampled(p, m, input, dt, 0, dt / 2.0, kHorizon);

  Response out;
  out.diverged = r.metrics.diverged;
  for (int j = 0; j < grid_points(); ++j) {
    const auto k = static_cast<std::size_t>(std::lround(j * kGridStep / dt));
    if (k >= r.samples.size()) break;
    EXPECT_NEAR(r.samples[k].t, j * kGridStep, test::kTimeTol);
    out.x_p.push_back(r.samples[k].x(0));
    out.x_ideal.push_back(r.samples[k].x_ideal(0));
  }
  return out;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

double peak(const std::vector<double>& a) {
  double d = 0.0;
  for (double v : a) d = std::max(d, std::abs(v));
  return d;
}

/// Parameters around the paper's example (plant, impedance, gains within a decade of Sec. 3.5),
/// and errors drawn uniformly in [-0.5, 0.5]^3, shrunk until all three composed loops are stable
/// with a margin: every real part below -0.5 1/s.
Params random_case(std::mt19937_64& rng) {
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
  };
  Params p;
  p.plant = {log_uniform(2.0, 20.0), log_uniform(100.0, 2000.0), log_uniform(500.0, 1e4)};
  p.impedance = {log_uniform(5.0, 50.0), log_uniform(100.0, 1000.0), log_uniform(1000.0, 1e4)};
  p.pb = {log_uniform(1000.0, 1e4), log_uniform(50.0, 150.0)};
  p.im = {log_uniform(1.0, 100.0), log_uniform(10.0, 150.0)};
  p.im_step = log_uniform(2e-3, 2e-2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (double scale = 1.0;; scale *= 0.7) {
    p.errors = {scale * u(rng), scale * u(rng), scale * u(rng)};
    bool stable = true;
    for (Method m : kMethods) {
      stable &= analysis1d::analyze_eigenvalues(analysis1d::compose_closed_loop(p, m)).max_real_part < -0.5;
    }
    if (stable) return p;
  }
}

TEST(AnalysisMeetsControllers, TheLinearAxisIsEquationSix) {
  // H qddot + h = tau - J^T F with the 1-D plant's numbers: M xddot = -B xdot - K x - F + tau
  const LinearAxis a({7.5, 1400.0, 3500.0});
  const JointVector q = JointVector::Constant(1, 0.02), qdot = JointVector::Constant(1, -0.3);
  const double qddot = 4.0;
  RobotData d = a.make_data();
  a.compute(q, qdot, d);
  EXPECT_DOUBLE_EQ(d.H(0, 0) * qddot + d.h(0), 7.5 * 4.0 + 1400.0 * -0.3 + 3500.0 * 0.02);
  EXPECT_EQ(d.X_WE.translation(), Eigen::Vector3d(0.02, 0.0, 0.0));
  EXPECT_EQ(d.J_WE.col(0), (SpatialVector() << 1.0, 0.0, 0.0, 0.0, 0.0, 0.0).finished());
  EXPECT_TRUE(d.Jdot_qdot_WE.isZero(0.0));
  EXPECT_DOUBLE_EQ(d.V_WE(0), -0.3);
  // the task x: the inverse kinematics of the generic DLS gives q = x
  const IkResult ik = inverse_kinematics_dls(a, TaskAxes::parse("x").value(), TaskVector::Constant(1, 0.3), q,
                                             DlsSettings{}, d);
  EXPECT_EQ(ik.status, IkStatus::kOk);
  EXPECT_NEAR(ik.q(0), 0.3, DlsSettings{}.tolerance);
  EXPECT_TRUE(LinearAxisParams{}.validate().empty());
  EXPECT_FALSE((LinearAxisParams{0.0, 1.0, 1.0}.validate().empty()));
}

TEST(AnalysisMeetsControllers, SimulatedResponsesConvergeToTheComposedLoopsAtFirstOrder) {
  std::mt19937_64 rng(test::kSeed);
  // the paper's example and five random cases; under the sanitizers (make test's second build)
  // the paper's and one random case
  const int kCases = test::kSanitizedBuild ? 2 : 6;
  const double dts[] = {5e-4, 2.5e-4, 1.25e-4};
  for (int c = 0; c < kCases; ++c) {
    // the paper's own example first, then random parameters and errors
    Params p = analysis1d::paper_example();
    if (c == 0) {
      p.errors = {0.3, 0.03, -0.2};
    } else {
      p = random_case(rng);
    }
    for (Method m : kMethods) {
      for (Input input : {Input::kForceStep, Input::kX0Step, Input::kX0Ramp}) {
        const std::vector<double> exact = exact_plant_response(p, m, input);
        double errors[3];
        std::vector<double> x[3];
        for (int i = 0; i < 3; ++i) {
          const Response run = simulate(p, m, input, dts[i]);
          ASSERT_FALSE(run.diverged) << "case " << c << " " << method_name(m) << " " << input_name(input);
          ASSERT_EQ(run.x_p.size(), exact.size());
          errors[i] = max_difference(run.x_p, exact);
          x[i] = run.x_p;
        }
        // Richardson: with x(dt) = x_exact + C dt + O(dt^2), 2 x(dt / 2) - x(dt) = x_exact + O(dt^2)
        std::vector<double> extrapolated(exact.size());
        for (std::size_t j = 0; j < exact.size(); ++j) extrapolated[j] = 2.0 * x[2][j] - x[1][j];
        const double richardson = max_difference(extrapolated, exact);
        const double order = std::log2(errors[1] / errors[2]);
        const std::string what = "case " + std::to_string(c) + " " + std::string(method_name(m)) + " " +
                                 input_name(input) + ": errors " + std::to_string(errors[0]) + ", " +
                                 std::to_string(errors[1]) + ", " + std::to_string(errors[2]) + " m, extrapolated " +
                                 std::to_string(richardson) + " m, peak " + std::to_string(peak(exact)) + " m";
        // at the rate expected: first order
        EXPECT_NEAR(order, 1.0, test::kConvergenceOrderTol) << what;
        // and to the composed loop, not to some other limit: extrapolating removes the error
        EXPECT_LT(richardson, test::kRichardsonResidualRatio * errors[2]) << what;
        EXPECT_NEAR(std::log2(errors[0] / errors[1]), 1.0, 2.0 * test::kConvergenceOrderTol) << what;
      }
    }
  }
}

TEST(AnalysisMeetsControllers, TheSimulationsIdealReferenceIsTheComposedModel) {
  // x_ideal of the simulation (RK4 at dt/2) against the composed loop's x_m, exactly: the
  // desired impedance under the same inputs, independent of the method and of the errors
  const Params p = analysis1d::paper_example();
  for (Input input : {Input::kForceStep, Input::kX0Step, Input::kX0Ramp}) {
    const Augmented z = augmented(p, Method::kPositionBased, input);
    const Response run = simulate(p, Method::kPositionBased, input, 1e-4);
    double worst = 0.0, scale = 0.0;
    for (std::size_t j = 0; j < run.x_ideal.size(); ++j) {
      const double x_m = z.at(static_cast<double>(j) * kGridStep, analysis1d::kXm);
      worst = std::max(worst, std::abs(run.x_ideal[j] - x_m));
      scale = std::max(scale, std::abs(x_m));
    }
    // the reference holds x_0 over each 50 us plant step: first order in the plant step
    EXPECT_LT(worst, test::kReferenceRelTol * scale) << input_name(input) << ": " << worst << " of " << scale;
  }
}

TEST(AnalysisMeetsControllers, TheSampledLoopIsTheSimulatedLoopAtEverySample) {
  // sampled_loop.hpp's Phi and Gamma, stepped from rest, against the real controllers in the
  // simulation at the same period and delay, sample by sample: the same loop, so they agree to
  // the plant's RK4 error (a 50 us step: (lambda h)^5 ~ 1e-10 for the plant's fastest pole)
  Params p = analysis1d::paper_example();
  p.errors = {0.3, 0.03, -0.2};
  constexpr double kPlantStep = 5e-5;
  int compared = 0;
  for (double period : {0.01, 0.002}) {
    for (int delay : {0, 1, 2}) {
      for (Method m : kMethods) {
        for (Input input : {Input::kForceStep, Input::kX0Step}) {
          analysis1d::SampledSettings s;
          s.period = period;
          s.delay = delay;
          analysis1d::AccuracySettings a;
          a.force_step = kForce;
          a.x0_step = kX0;
          a.duration = kHorizon;
          const analysis1d::TimeResponse predicted = analysis1d::sampled_time_response(
              p, m, input == Input::kForceStep ? analysis1d::ResponseKind::kForceStep : analysis1d::ResponseKind::kX0Step, a, s);
          const SimulationResult r = run_sampled(p, m, input, period, delay, kPlantStep, kHorizon);
          ASSERT_GE(r.samples.size() + 1, predicted.x_p.size());
          double worst = 0.0, scale = 0.0;
          for (std::size_t k = 0; k < r.samples.size(); ++k) {
            worst = std::max(worst, std::abs(r.samples[k].x(0) - predicted.x_p[k]));
            scale = std::max(scale, std::abs(predicted.x_p[k]));
          }
          EXPECT_LT(worst, 1e-7 * scale) << method_name(m) << " T " << period << " delay " << delay << " "
                                         << input_name(input) << ": " << worst << " of " << scale;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 36);
}

TEST(AnalysisMeetsControllers, AnUnstableSampledLoopGrowsAtItsDominantEigenvalue) {
  // an estimated damping just past each method's sampled-data bound at T = 10 ms (DB-IC 0.077,
  // IM-IC 0.128, PB-IC 0.427; test_sampled_loop.cpp): the simulated response's envelope grows by
  // |z_max| per sample, the envelope taken as the peak over one oscillation of the dominant pair
  for (const auto& [m, eps_b] : {std::pair{Method::kDynamicsBased, 0.09}, std::pair{Method::kInstantaneousModel, 0.15},
                                 std::pair{Method::kPositionBased, 0.5}}) {
    Params p = analysis1d::paper_example();
    p.errors = {0.0, eps_b, 0.0};
    analysis1d::SampledSettings s;
    s.period = 0.01;
    const analysis1d::SampledEigenAnalysis e = analysis1d::analyze_sampled(analysis1d::compose_sampled_loop(p, m, p.errors, s));
    ASSERT_GT(e.controller_radius, 1.0) << method_name(m);
    const double rate = std::log(e.controller_radius) / s.period;  // [1/s]
    // one oscillation of the dominant pair, in samples (at least 2)
    const double angle = std::abs(std::arg(e.controller(0)));
    const int window = std::max(2, static_cast<int>(std::ceil(2.0 * std::acos(-1.0) / std::max(angle, 1e-3))));
    const double duration = std::min(20.0, std::max(2.0, 12.0 / rate));
    // RK4 at 0.2 ms: (lambda h)^5 / 120 ~ 1e-9 per step for the plant's fastest pole (190 1/s)
    const SimulationResult r = run_sampled(p, m, Input::kForceStep, s.period, 0, 2e-4, duration);
    const std::size_t n = r.samples.size();
    ASSERT_GT(n, static_cast<std::size_t>(4 * window)) << method_name(m);
    auto envelope = [&](std::size_t end) {
      double v = 0.0;
      for (std::size_t k = end - static_cast<std::size_t>(window); k < end; ++k) v = std::max(v, std::abs(r.samples[k].x(0)));
      return v;
    };
    const std::size_t late = n, early = n / 2;
    const double measured = std::log(envelope(late) / envelope(early)) / (static_cast<double>(late - early) * s.period);
    EXPECT_NEAR(measured, rate, 0.05 * rate) << method_name(m) << ": |z| = " << e.controller_radius;
  }
}

}  // namespace
}  // namespace impctl
