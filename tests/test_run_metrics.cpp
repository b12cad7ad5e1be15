// The metric definitions that decide every Fig. 5-9 verdict (run_metrics.hpp), on hand-built
// sample sequences whose answers are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "impctl/robot/task_axes.hpp"
#include "impctl/sim/run_metrics.hpp"

namespace impctl {
namespace {

using Sample = SimulationSample;
using Vec1 = Eigen::Matrix<double, 1, 1>;
constexpr double kMetricsDt = 0.01;

// A run written as strings, one character a sample:
//   x0:      'i' x_0 at its full depth beyond the wall (1 cm), 'r' beyond it on a ramp (half
//            way), '.' outside
//   contact: 'c' the robot in contact, '.' not
std::vector<Sample> run(const std::string& x0, const std::string& contact) {
  EXPECT_EQ(x0.size(), contact.size());
  std::vector<Sample> v;
  for (std::size_t k = 0; k < x0.size(); ++k) {
    Sample s;
    s.t = kMetricsDt * static_cast<double>(k);
    s.q = s.qdot = s.tau = s.q_d = Vec1::Zero();
    s.x = s.xdot = s.x_ideal = s.xdot_ideal = s.x0 = s.reference = Vec1::Zero();
    s.force = s.force_ideal = s.force_measured = Vec1::Zero();
    s.x0_depth = x0[k] == 'i' ? 0.01 : x0[k] == 'r' ? 0.005 : -0.01;
    s.in_contact = contact[k] == 'c';
    s.ideal_in_contact = false;
    v.push_back(s);
  }
  return v;
}

RunMetrics metrics(const std::vector<Sample>& v) { return run_metrics(v, kMetricsDt); }

TEST(RunMetrics, ALossInsideAPhaseCountsWithItsTimeOut) {
  //                          0123456789012
  const auto m = metrics(run("..iiiiiiii...", "...cccccc...."));
  // contact from sample 3; sample 9 (x_0 still inside) is out: one loss, one period out
  EXPECT_EQ(m.contact_losses, 1);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, kMetricsDt);
}

// max_phase_contact_losses tells one bounce per phase (a hard impact) from a phase that makes and
// breaks contact repeatedly (Fig. 9's contact instability): the total alone cannot
TEST(RunMetrics, TheMostLossesInOnePhaseAndTheFirstLossTimeTellABounceFromMakeAndBreak) {
  //                 0         1         2
  //                 0123456789012345678901234
  const auto bounce = metrics(run("..iiiiiiii....iiiiiiii...", "...c.ccccc.....c.ccccc..."));
  EXPECT_EQ(bounce.contact_losses, 2);            // samples 4 and 16
  EXPECT_EQ(bounce.max_phase_contact_losses, 1);  // one in each phase
  EXPECT_DOUBLE_EQ(bounce.first_contact_loss_at, 4 * kMetricsDt);
  const auto chatter = metrics(run("..iiiiiiii....iiiiiiii...", "...cccccccc....c.c.c.c..."));
  EXPECT_EQ(chatter.contact_losses, 3);            // none in the first phase, 16, 18, 20 in the second
  EXPECT_EQ(chatter.max_phase_contact_losses, 3);
  EXPECT_DOUBLE_EQ(chatter.first_contact_loss_at, 16 * kMetricsDt);
  const auto none = metrics(run("..iiiiiiii...", "...ccccccc..."));
  EXPECT_EQ(none.max_phase_contact_losses, 0);
  EXPECT_DOUBLE_EQ(none.first_contact_loss_at, 0.0);
}

// min_force_after_impact: how near a phase came to losing contact after its impact: the force's
// least value once it has begun to fall (its rise on the first samples in contact excluded)
TEST(RunMetrics, TheLeastForceAfterTheImpactsPeakIsTheMarginToALoss) {
  //                 0123456789012
  auto v = run("..iiiiiiii...", "...ccccccc...");
  const double force[] = {0, 0, 0, 10, 50, 80, 40, 30, 60, 55, 0, 0, 0};  // peak at 5, falls to 30 at 7
  for (std::size_t k = 0; k < v.size(); ++k) v[k].force(0) = force[k];
  EXPECT_DOUBLE_EQ(metrics(v).min_force_after_impact, 30.0);  // not the 10 of the first touch
  // the same phase, then a second whose rebound comes nearer: the least over the phases
  auto w = run("..iiiiiiii....iiiiii...", "...ccccccc.....ccccc...");
  const double force2[] = {0, 0, 0, 10, 50, 80, 40, 30, 60, 55, 0, 0, 0, 0, 0, 20, 90, 12, 70, 70, 0, 0, 0};
  for (std::size_t k = 0; k < w.size(); ++k) w[k].force(0) = force2[k];
  EXPECT_DOUBLE_EQ(metrics(w).min_force_after_impact, 12.0);
  // a loss: 0
  auto lost = run("..iiiiiiii...", "...ccc.ccc...");
  const double force3[] = {0, 0, 0, 10, 50, 20, 0, 30, 60, 55, 0, 0, 0};
  for (std::size_t k = 0; k < lost.size(); ++k) lost[k].force(0) = force3[k];
  EXPECT_DOUBLE_EQ(metrics(lost).min_force_after_impact, 0.0);
}

TEST(RunMetrics, ALossExactlyAtThePhaseBoundaryIsNoLoss) {
  // contact ends in the very sample where x_0 leaves the wall (sample 10): x_0 pulls it out
  const auto m = metrics(run("..iiiiiiii...", "...ccccccc..."));
  EXPECT_EQ(m.contact_losses, 0);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 0.0);
}

TEST(RunMetrics, ALossOfOneSampleIsOneLossOfOnePeriod) {
  const auto m = metrics(run("..iiiiiiii...", "...ccc.ccc..."));
  EXPECT_EQ(m.contact_losses, 1);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, kMetricsDt);
  // two short losses in one phase
  const auto two = metrics(run("..iiiiiiii...", "...c.c.ccc..."));
  EXPECT_EQ(two.contact_losses, 2);
  EXPECT_DOUBLE_EQ(two.time_out_of_contact, 2 * kMetricsDt);
}

TEST(RunMetrics, ContactNeverMadeIsNoLossAndNoTimeOut) {
  const auto m = metrics(run("..iiiiiiii...", "............."));
  EXPECT_EQ(m.contact_losses, 0);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 0.0);
}

TEST(RunMetrics, TimeBeforeTheFirstContactOfAPhaseIsNotOutOfContact) {
  // the approach (samples 2-5 inside, not yet touching) is not time out of contact
  const auto m = metrics(run("..iiiiiiii...", "......cccc..."));
  EXPECT_EQ(m.contact_losses, 0);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 0.0);
}

TEST(RunMetrics, ABounceWhileX0IsOutsideIsNoLoss) {
  // the robot touches and leaves twice while x_0 is outside (samples 10-15)
  const auto m = metrics(run("..iiiiiiii......", "...ccccccccc.c.."));
  EXPECT_EQ(m.contact_losses, 0);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 0.0);
}

TEST(RunMetrics, EachPhaseStartsAfresh) {
  // phase 1 ends in contact; phase 2 (samples 13-20) is entered out of contact: no loss at its
  // start, then one loss at sample 18
  //                          012345678901234567890123
  const auto m = metrics(run("..iiiiiiii...iiiiiiii...", "...ccccccc.....ccc.cc..."));
  EXPECT_EQ(m.contact_losses, 1);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, kMetricsDt);
}

TEST(RunMetrics, TheModelsLossesUseTheModelsContact) {
  auto v = run("..iiiiiiii...", ".............");
  for (std::size_t k = 3; k <= 9; ++k) v[k].ideal_in_contact = k != 6;
  const auto m = metrics(v);
  EXPECT_EQ(m.ideal_contact_losses, 1);
  EXPECT_EQ(m.contact_losses, 0);
}

// "in contact where the ideal model is": the samples with the model in contact, and those of them
// inside a phase, after the robot's first touch, with the robot out of it
TEST(RunMetrics, TimeOutOfTheModelsContactCountsTheModelsContactSamplesTheRobotMisses) {
  //                 0123456789012
  auto v = run("..iiiiiiii...", "....cc.ccc.c.");
  for (std::size_t k = 0; k < v.size(); ++k) v[k].ideal_in_contact = k >= 3 && k <= 11;  // 9 samples
  const auto m = metrics(v);
  EXPECT_DOUBLE_EQ(m.ideal_contact_time, 9 * kMetricsDt);
  // sample 6 only: 3 is before the robot's first touch (a late arrival), 10 after x_0 has left
  EXPECT_DOUBLE_EQ(m.time_out_of_ideal_contact, kMetricsDt);
}

TEST(RunMetrics, SteadyForceIsTheMeanOverTheLastQuarterOfEachCompletedPhase) {
  // phase 1: samples 2-11 (n = 10, window floor(10/4) = 2: samples 10, 11);
  // phase 2: samples 14-21 (n = 8, window 2: samples 20, 21)
  //                   0123456789012345678901234
  auto v = run("..iiiiiiiiii..iiiiiiii...", ".........................");
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].force(0) = static_cast<double>(k);             // |F| = k
    v[k].force_ideal(0) = -2.0 * static_cast<double>(k);  // |F| = 2k
  }
  const auto m = metrics(v);
  EXPECT_DOUBLE_EQ(m.steady_force, (10.0 + 11.0 + 20.0 + 21.0) / 4.0);
  EXPECT_DOUBLE_EQ(m.ideal_steady_force, 2.0 * (10.0 + 11.0 + 20.0 + 21.0) / 4.0);
  EXPECT_DOUBLE_EQ(m.peak_force, 24.0);
  EXPECT_DOUBLE_EQ(m.ideal_peak_force, 48.0);
}

TEST(RunMetrics, APhaseShorterThanFourSamplesHasNoWindow) {
  auto v = run("..iii...", "........");
  for (auto& s : v) s.force(0) = 5.0;
  EXPECT_DOUBLE_EQ(metrics(v).steady_force, 0.0);  // floor(3/4) = 0 samples
}

TEST(RunMetrics, ARunThatDivergesMidwayCountsOnlyItsCompletedPhases) {
  // the run stops at sample 17, in the middle of its second inside phase
  //                   012345678901234567
  auto v = run("..iiiiiiii...iiiii", "...ccccccc....c.cc");
  for (std::size_t k = 0; k < v.size(); ++k) v[k].force(0) = k < 13 ? 100.0 : 1e6;
  RunMetrics known;
  known.diverged = true;
  known.diverged_at = 0.17;
  known.status = "diverged: end-effector speed above simulation.divergence_speed";
  const auto m = run_metrics(v, kMetricsDt, known);
  EXPECT_DOUBLE_EQ(m.steady_force, 100.0);  // phase 1 only (samples 8, 9)
  EXPECT_EQ(m.contact_losses, 1);           // the loss at 15 happened before the end
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, kMetricsDt);
  EXPECT_DOUBLE_EQ(m.peak_force, 1e6);
  EXPECT_TRUE(m.diverged);
  EXPECT_DOUBLE_EQ(m.diverged_at, 0.17);
  EXPECT_EQ(m.status, known.status);
}

// ---------------------------------------------------------------- holds: x_0 at its full depth
// A ramped approach (configs/panda-wall.yaml's): x_0 crosses the wall on its way in ('r'), holds
// its depth ('i'), and crosses it again on its way out ('r'). The counts are over the hold.

TEST(RunMetrics, APhasesHoldIsFromItsFirstToItsLastSampleAtFullDepth) {
  //                                  0123456789012345
  const auto phases = inside_phases(run("..rriiiiiirr....", "................"));
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_EQ(phases[0].begin, 2);
  EXPECT_EQ(phases[0].end, 12);
  EXPECT_EQ(phases[0].hold_begin, 4);
  EXPECT_EQ(phases[0].hold_end, 10);
  // a step (the paper's task): the hold is the whole phase; a dip in the middle stays in the hold
  //                                   012345678901
  const auto step = inside_phases(run("..iiiriii...", "............"));
  ASSERT_EQ(step.size(), 1u);
  EXPECT_EQ(step[0].hold_begin, 2);
  EXPECT_EQ(step[0].hold_end, 9);
  // within kHoldTolerance of the deepest is at full depth; twice it is not
  auto near = run("..iiii...", ".........");
  near[2].x0_depth -= 0.5 * kHoldTolerance;
  near[5].x0_depth -= 2.0 * kHoldTolerance;
  const auto n = inside_phases(near);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].hold_begin, 2);
  EXPECT_EQ(n[0].hold_end, 5);
  // a run that ends with x_0 inside: its phase ends with the run
  const auto open = inside_phases(run("..rriii", "......."));
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].end, 7);
  EXPECT_EQ(open[0].hold_begin, 4);
  EXPECT_EQ(open[0].hold_end, 7);
}

TEST(RunMetrics, LeavingTheWallOnTheRampOutIsNoLoss) {
  // the robot touches on the ramp in (3), presses through the hold (4-9) and leaves on the ramp
  // out (10), x_0 still beyond the wall: a planned departure. The ideal model does the same.
  //                 0123456789012345
  auto v = run("..rriiiiiirr....", "...ccccccc......");
  for (std::size_t k = 0; k < v.size(); ++k) v[k].ideal_in_contact = v[k].in_contact;
  const auto m = metrics(v);
  EXPECT_EQ(m.contact_losses, 0);
  EXPECT_EQ(m.ideal_contact_losses, 0);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 0.0);  // 10 and 11 are out of contact, not in the hold
  EXPECT_DOUBLE_EQ(m.first_contact_loss_at, 0.0);
}

TEST(RunMetrics, AReboundInTheHoldIsALoss) {
  // touched on the ramp in (3): out at 4, the hold's first sample (an impact's rebound), back at
  // 5, out at 7 for two samples; then the planned departure on the ramp out (10)
  //                 0123456789012345
  auto v = run("..rriiiiiirr....", "...c.cc..cc.....");
  const auto m = metrics(v);
  EXPECT_EQ(m.contact_losses, 2);  // 4 and 7
  EXPECT_EQ(m.max_phase_contact_losses, 2);
  EXPECT_DOUBLE_EQ(m.first_contact_loss_at, 4 * kMetricsDt);
  EXPECT_DOUBLE_EQ(m.time_out_of_contact, 3 * kMetricsDt);  // 4, 7, 8
}

TEST(RunMetrics, SteadyForceIsOverTheLastQuarterOfTheHold) {
  // hold 4-11 (n = 8, window 2: samples 10, 11); the ramp out (12, 13) is not in it
  //                 0123456789012345
  auto v = run("..rriiiiiiiirr..", "................");
  for (std::size_t k = 0; k < v.size(); ++k) v[k].force(0) = static_cast<double>(k);
  EXPECT_DOUBLE_EQ(metrics(v).steady_force, (10.0 + 11.0) / 2.0);
}

TEST(RunMetrics, TheLeastForceAfterTheImpactIsTakenInTheHold) {
  // the impact peaks on the ramp in (3 -> 4 falls); on the ramp out the force falls to 5: not a
  // margin to a loss, x_0 is leaving
  //                 0123456789012345
  auto v = run("..rriiiiiirr....", "...cccccccc.....");
  const double force[] = {0, 0, 0, 90, 60, 40, 30, 35, 35, 35, 5, 0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < v.size(); ++k) v[k].force(0) = force[k];
  EXPECT_DOUBLE_EQ(metrics(v).min_force_after_impact, 30.0);
}

TEST(RunMetrics, ImpedanceErrorRmsAndPeak) {
  auto v = run("....", "....");
  const double e[] = {3.0, -4.0, 0.0, 1.0};
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].x(0) = 0.5 + e[k];
    v[k].x_ideal(0) = 0.5;
  }
  const auto m = metrics(v);
  EXPECT_DOUBLE_EQ(m.rms_impedance_error, std::sqrt((9.0 + 16.0 + 0.0 + 1.0) / 4.0));
  EXPECT_DOUBLE_EQ(m.peak_impedance_error, 4.0);
}

TEST(RunMetrics, A6DRunsTranslationAndRotationErrorsAreKeptApart) {
  // the translation error in metres and the rotation error |log(R R_model^T)| in radians, each
  // known by construction: the rotation applied on the left of a model orientation far from the
  // identity (a difference of rotation vectors component by component would not give it)
  const TaskAxes axes = TaskAxes::all();
  const Eigen::Vector3d dp[] = {{0.003, 0.004, 0.0}, {0.0, 0.0, -0.012}, {0.0, 0.0, 0.0}, {0.001, 0.002, 0.002}};
  const double theta[] = {0.02, 0.05, 0.0, 0.1};
  const Eigen::Vector3d axis[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d(1.0, 1.0, 0.0).normalized(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  std::vector<Sample> v;
  for (int k = 0; k < 4; ++k) {
    Sample s;
    s.t = kMetricsDt * k;
    s.q = s.qdot = s.tau = s.q_d = Vec1::Zero();
    s.xdot = s.xdot_ideal = s.x0 = s.reference = TaskVector::Zero(6);
    s.force = s.force_ideal = s.force_measured = TaskVector::Zero(6);
    Eigen::Isometry3d model = Eigen::Isometry3d::Identity();
    model.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    model.translation() = Eigen::Vector3d(0.5, -0.1, 0.4 + 0.01 * k);
    Eigen::Isometry3d robot = model;
    robot.linear() = Eigen::AngleAxisd(theta[k], axis[k]).toRotationMatrix() * model.linear();
    robot.translation() += dp[k];
    s.x = axes.coordinates(robot);
    s.x_ideal = axes.coordinates(model);
    v.push_back(s);
  }
  const RunMetrics m = run_metrics(v, kMetricsDt, {}, &axes);
  // 5, 12, 0, 3 mm; 0.02, 0.05, 0, 0.1 rad
  EXPECT_NEAR(m.rms_impedance_error, std::sqrt((25.0 + 144.0 + 0.0 + 9.0) / 4.0) * 1e-3, 1e-12);
  EXPECT_NEAR(m.peak_impedance_error, 0.012, 1e-12);
  EXPECT_NEAR(m.rms_orientation_error, std::sqrt((0.0004 + 0.0025 + 0.0 + 0.01) / 4.0), 1e-12);
  EXPECT_NEAR(m.peak_orientation_error, 0.1, 1e-12);
  // a translational task of the same run: its error is the translation alone, no orientation
  std::vector<Sample> t = v;
  const TaskAxes xyz = TaskAxes::translation();
  for (Sample& s : t) {
    s.x = s.x.head(3).eval();
    s.x_ideal = s.x_ideal.head(3).eval();
  }
  const RunMetrics mt = run_metrics(t, kMetricsDt, {}, &xyz);
  EXPECT_NEAR(mt.rms_impedance_error, m.rms_impedance_error, 1e-15);
  EXPECT_EQ(mt.peak_orientation_error, 0.0);
}

TEST(RunMetrics, TorqueAndGuardBookkeeping) {
  auto v = run("....", "....");
  const double tau[] = {0.0, 2.0, -1.0, -1.5};
  for (std::size_t k = 0; k < v.size(); ++k) v[k].tau(0) = tau[k];
  v[2].guard.fault = Fault::kNonFiniteForce;
  v[2].guard.holding = v[3].guard.holding = true;
  v[3].guard.fault = Fault::kNonFiniteForce;
  v[1].guard.rate_limited = 1;
  v[3].guard.torque_limited = 1;
  v[1].jacobian.sigma_min = 0.3;
  v[2].jacobian.sigma_min = 0.01;
  v[2].jacobian.status = JacobianStatus::kNearSingular;
  const auto m = metrics(v);
  EXPECT_DOUBLE_EQ(m.peak_torque, 2.0);
  EXPECT_DOUBLE_EQ(m.peak_torque_rate, 3.0 / kMetricsDt);  // 2 -> -1
  EXPECT_EQ(m.fault, "non_finite_force");
  EXPECT_DOUBLE_EQ(m.fault_at, 0.02);
  EXPECT_EQ(m.held_cycles, 2);
  EXPECT_EQ(m.rate_limited_cycles, 1);
  EXPECT_EQ(m.torque_limited_cycles, 1);
  EXPECT_EQ(m.near_singular_cycles, 1);
  EXPECT_DOUBLE_EQ(m.min_jacobian_sigma, 0.01);
}

TEST(RunMetrics, NoSamplesGiveWhatTheRunKnew) {
  RunMetrics known;
  known.status = "diverged: non-finite state or torque";
  const auto m = run_metrics(std::vector<Sample>{}, kMetricsDt, known);
  EXPECT_EQ(m.status, known.status);
  EXPECT_EQ(m.contact_losses, 0);
}

}  // namespace
}  // namespace impctl
