#pragma once
// Every tolerance the tests compare with, named, each with why it is that size. A test that
// needs a new one adds it here; none is widened to make a test pass.

namespace impctl::test {

// --- the same quantity computed two ways in floating point
/// a closed form against the library's value of it, or two algebraically equal forms: a
/// handful of flops on values within a few decades of 1, so agreement to ~1e-15 relative is
/// expected and 1e-12 leaves room for cancellation (absolute where the value is O(1), relative
/// where the test scales it)
inline constexpr double kRoundoffTol = 1e-12;
/// absolute, on values of O(1) to O(1e3) [SI]: a few dozen flops, or a factorisation or an
/// analytic inverse (IK, J^-1, an SVD) against another route to the same number
inline constexpr double kNumericAbsTol = 1e-9;
/// relative: a PB-IC or IM-IC torque by hand against the library, through the analytic IK and a
/// second Jacobian at q_d, whose errors add to a few 1e-10
inline constexpr double kHandLawViaIkRelTol = 1e-8;
/// a number written in the test with seven significant digits (the printed eigenvalues)
inline constexpr double kSevenDigitsTol = 1e-6;
/// sample times [s]: k dt against j step for the same instant (k up to 1e4 products and sums)
inline constexpr double kTimeTol = 1e-9;
/// [N m]: a torque of the closed loop (the guard's hold) against the same law by hand, on
/// torques up to 1e2 N m
inline constexpr double kHandLawAbsTol = 1e-9;
/// two compositions of the same closed loop (a handful of flops each entry)
inline constexpr double kMatrixRelTol = 1e-12;
/// closed-form roots against a general eigensolver (conditioning of a double root)
inline constexpr double kEigenRelTol = 1e-9;
/// a control law written out by hand with exact inverses against the library's damped solves,
/// which are exact outside the singular region but factorise differently
inline constexpr double kHandLawRelTol = 1e-9;

// --- numerical methods against exact answers
/// absolute, on an error eps: the bisection's own stopping tolerance
inline constexpr double kBisectionTol = 1e-9;
/// absolute [m]: RK4 at h = 1e-4 s against the matrix exponential (local error O(h^5))
inline constexpr double kRk4AgreementTol = 1e-9;

// --- the sampled closed loop against the continuous analysis
/// on the observed convergence order log2(e(dt) / e(dt / 2)) of the real controllers on the 1-D
/// plant against the composed loop's exact response, expected 1 (zero-order hold); measured
/// over the test's 54 responses within 0.03 of 1 at dt = 0.25 -> 0.125 ms
inline constexpr double kConvergenceOrderTol = 0.1;
/// Richardson: 2 x(dt / 2) - x(dt) leaves O(dt^2) of the composed loop's response; its distance
/// to the exact response as a fraction of e(dt / 2), measured at most 0.10 (a stiff random case),
/// typically 0.005. A law that converges to another loop leaves a fraction near 1
inline constexpr double kRichardsonResidualRatio = 0.25;
/// relative to the response's peak: the simulation's ideal impedance (RK4, x_0 held over each
/// plant step) against the composed loop's x_m; measured 5.6e-5 for the ramp at a 50 us step
/// (first order in the step, x_0 being held), 1.3e-13 for the steps
inline constexpr double kReferenceRelTol = 1e-4;

// --- robot models: two libraries, one arm
/// absolute [m, rad, kg m^2, N m]: KDL, MuJoCo and the closed forms on the same arm, where each
/// computes from the same numbers (the two-link arm; the Panda with diagonal inertias): a few
/// hundred flops on values of O(1) to O(10), measured below 1e-14
inline constexpr double kModelAgreementTol = 1e-12;
/// relative to the largest entry: H and h of the Panda with its full (non-diagonal) link
/// inertias. MuJoCo keeps an inertia as principal moments and axes, found by its iterative 3x3
/// eigensolver, and rebuilds the tensor from them; the rebuilt tensor differs from the file's by
/// ~1e-8 relative, so H and h do too (measured 4.0e-8 on H, 2.4e-9 on h, over 25 states). The diagonal-inertia Panda agrees to
/// kModelAgreementTol, which shows the difference is that and nothing else
inline constexpr double kMujocoInertiaRelTol = 1e-7;
/// absolute: central differences at step 1e-6 against an analytic Jacobian or Jdot qdot
/// (truncation ~1e-12 times the third derivative, roundoff ~1e-16 / 1e-6 = 1e-10 per entry)
inline constexpr double kFiniteDifferenceTol = 1e-8;

// --- regression
/// relative, on the golden metrics (tests/golden/scenario-metrics.json; counts are exact): the
/// runs are deterministic, the margin only absorbs another compiler's rounding
inline constexpr double kGoldenRelTol = 1e-6;

// --- steady states against closed forms
/// the ideal impedance's mean force over the last quarter of an inside phase against the springs
/// in series K_m K_e / (K_m + K_e) (x_inside - x_wall): the transient left after 0.75 s of a phase
/// (zeta omega = 17.5 1/s against the wall) is below 1e-5; measured 4e-6
inline constexpr double kSteadyForceRelTol = 1e-5;
/// the same for a controlled robot: the inner loop's and the model's offsets add up to 0.3%
inline constexpr double kRobotSteadyForceRelTol = 1e-2;

}  // namespace impctl::test
