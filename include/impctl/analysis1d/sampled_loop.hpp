#pragma once
// The 1-D closed loops as the controllers really run them: the plant (Eq. 6) in continuous time,
// the controller sampled every control period T, its torque held over the period (zero-order
// hold) and applied after a computation delay of d whole samples. Beyond the paper, whose
// analysis (closed_loop.hpp) is in continuous time.
//
// The state at sample k, over the continuous loop's X = [x_m, x_p, xdot_m, xdot_p] and the
// torques still in flight (the oldest first),
//
//   xi_k = [x_m, x_p, xdot_m, xdot_p, tau_{k-d}, ..., tau_{k-1}]            (4 + d)
//   xi_{k+1} = Phi xi_k + Gamma V_k,   V_k = [x_0, xdot_0, F_int] held over the period
//
// and one step of it is what the code does in one control cycle (src/control/db_ic.cpp,
// reference_tracking.cpp, src/sim/simulation.cpp):
//
//   a_cmd,k  = the law's acceleration command at the measured x_p, xdot_p (closed_loop.hpp:
//              DB-IC's Eq. 8; PB-IC's Eq. 8 at its model's current state x_m; IM-IC's Eq. 21,
//              the instantaneous model started at the measured state and stepped by Delta t
//              with its predictor)
//   tau_k    = K_hat x_p + B_hat xdot_p + M_hat a_cmd,k + F_int            (tau = -U, Eqs. 8, 21)
//   applied  = tau_{k-d}                      (the torque computed d samples ago; tau_k if d = 0)
//   plant    : exact over [kT, (k+1)T] with the applied torque and F_int held
//   PB-IC    : its model stepped by T with the force of sample k held (pb_scheme, as the code)
//   DB/IM-IC : x_m is the ideal model, stepped exactly (it takes no part in the loop)
//
// Phi is block triangular as A is: the model block [x_m, xdot_m] does not depend on the plant,
// so its eigenvalues (the impedance's, z = e^{lambda_m T} when stepped exactly) are apart from
// the controller's 2 + d over [x_p, xdot_p, the torques in flight]. Stable when every |z| < 1;
// z maps to the s-plane as ln(z) / T.

#include <array>
#include <Eigen/Core>
#include <complex>
#include <string>

#include "impctl/analysis1d/accuracy.hpp"
#include "impctl/analysis1d/params.hpp"
#include "impctl/analysis1d/robustness.hpp"
#include "impctl/method.hpp"

namespace impctl::analysis1d {

inline constexpr int kMaxSampledDelay = 8;

struct SampledSettings {
  double period = 0.01;  ///< control period T [s]
  int delay = 0;         ///< computation delay [whole samples], 0 .. kMaxSampledDelay
  /// How PB-IC's model advances over one period (the simulation's pb_scheme; exact by default).
  IntegrationScheme pb_scheme = IntegrationScheme::kExact;
};

/// Fields prefix + "period", prefix + "delay" (the CLI passes "--").
ParamErrors validate(const SampledSettings& s, const std::string& prefix = "sampled.");

struct SampledLoop {
  Eigen::MatrixXd phi;    ///< (4 + d) x (4 + d)
  Eigen::MatrixXd gamma;  ///< (4 + d) x 3, over V = [x_0, xdot_0, F_int]
  int delay = 0;
  double period = 0.0;
};

/// Phi and Gamma with the controller's estimates off by `errors` (Eq. 28).
SampledLoop compose_sampled_loop(const Params& p, Method method, const ModelErrors& errors, const SampledSettings& s);

/// The controller block of Phi: rows and columns [x_p, xdot_p, the torques in flight] ((2 + d) square).
Eigen::MatrixXd controller_block(const SampledLoop& loop);

/// Its characteristic polynomial det(zI - block), lowest degree first (monic, degree 2 + d). Affine
/// in the errors (polynomial_family.hpp).
Eigen::VectorXd controller_char_poly(const Params& p, Method method, const ModelErrors& errors,
                                     const SampledSettings& s);

struct SampledEigenAnalysis {
  std::array<std::complex<double>, 2> model;     ///< the model block's two eigenvalues z
  Eigen::VectorXcd controller;                   ///< the controller block's 2 + d, by modulus, descending
  Eigen::VectorXcd controller_s;                 ///< their s-plane equivalents ln(z) / T [1/s]
  std::array<std::complex<double>, 2> model_s;   ///< the model's, ln(z) / T
  double controller_radius = 0.0;                ///< max |z| over the controller block
  double spectral_radius = 0.0;                  ///< over all 4 + d
  bool stable = false;                           ///< spectral_radius < 1
};

SampledEigenAnalysis analyze_sampled(const SampledLoop& loop);

/// The controller's s-plane eigenvalues nearest the desired impedance's continuous pair (Eq. 9):
/// over the ordered choices of two of the 2 + d, the smallest larger distance (pair_distance).
/// [1/s]; the distance the tuner minimises in sampled data.
double sampled_pair_distance(const SampledEigenAnalysis& e, const EigenPair& model);

/// The interval of t along eps = p.errors + t d over which the controller block's spectral radius
/// stays below `radius`, exactly: every t where a root crosses the circle (circle_crossings), the
/// stretch around t = 0 between the nearest two. Ends as in robustness.hpp (the domain eps_M > -1).
StableInterval sampled_stable_interval(const Params& p, Method method, const SampledSettings& s,
                                       const ModelErrors& direction, double t_lower, double t_upper,
                                       double radius = 1.0);

/// The same by scan and bisection on the eigenvalues of Phi (the independent check).
StableInterval sampled_stable_interval_bisection(const Params& p, Method method, const SampledSettings& s,
                                                 const ModelErrors& direction, double t_lower, double t_upper,
                                                 double tolerance, int scan_points, double radius = 1.0);

/// x_p at the samples t_k = k T against the ideal model at t_k (exact), for the responses of
/// accuracy.hpp, the loop stepped by Phi and Gamma over `duration`.
TimeResponse sampled_time_response(const Params& p, Method method, ResponseKind kind, const AccuracySettings& a,
                                   const SampledSettings& s);

/// One method's sampled-data analysis, as `impctl analyze --sampled` prints it.
struct SampledMethodReport {
  Method method = Method::kDynamicsBased;
  SampledEigenAnalysis eigen;
  std::array<StableInterval, 3> robustness;        ///< eps_M, eps_B, eps_K alone, exactly (crossings)
  std::array<StableInterval, 3> robustness_check;  ///< the same by scan and bisection
};

/// All three methods at p.errors; each error searched over the robustness range, the others held.
std::array<SampledMethodReport, 3> analyze_sampled(const Params& p, const RobustnessSettings& r, const SampledSettings& s);

}  // namespace impctl::analysis1d
